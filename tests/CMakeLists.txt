find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# littoral_test(NAME SOURCES ... DEPENDS ... [GL] [LOCK resource])
# Unit tests are FooTest; tests that need an OpenGL context are FooGLTest, labelled "gl".
function(littoral_test name)
  cmake_parse_arguments(ARG "GL" "LOCK" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} littoral_test_support GTest::gtest_main GTest::gmock)
  littoral_apply_warnings(${name})
  set(labels unit)
  if(ARG_GL)
    set(labels gl)
  endif()
  set(lock "")
  if(ARG_LOCK)
    set(lock RESOURCE_LOCK ${ARG_LOCK})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}"
                       ENVIRONMENT "LITTORAL_SHADER_DIR=${PROJECT_SOURCE_DIR}/shaders" ${lock})
endfunction()

add_library(littoral_test_support STATIC support/test_paths.cpp)
target_include_directories(littoral_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(littoral_test_support PUBLIC littoral::core GTest::gtest)
target_compile_definitions(littoral_test_support PRIVATE
  LITTORAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LITTORAL_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")

littoral_test(core_test SOURCES core/closest_match_test.cpp core/counter_rng_test.cpp core/frame_selection_test.cpp
              core/image_files_test.cpp core/order_statistics_test.cpp core/parallel_test.cpp
              DEPENDS littoral::core)
littoral_test(scene_test SOURCES scene/scene_reader_test.cpp scene/plan_test.cpp scene/scene_doc_test.cpp
              scene/sensors_test.cpp DEPENDS littoral::scene)
littoral_test(geo_test SOURCES geo/scene_frame_test.cpp geo/sensor_pose_test.cpp geo/trajectory_test.cpp
              geo/camera_model_test.cpp geo/lens_distortion_test.cpp geo/frame_lattice_test.cpp
              DEPENDS littoral::geo GDAL::GDAL)
littoral_test(terrain_test SOURCES terrain/dem_reader_test.cpp terrain/geoid_test.cpp
              terrain/terrain_mesh_test.cpp DEPENDS littoral::terrain)
littoral_test(points_test SOURCES points/points_test.cpp points/fitted_map_test.cpp DEPENDS littoral::points littoral::lcc)
littoral_test(ladar_test SOURCES ladar/beam_test.cpp ladar/signal_model_test.cpp
              ladar/ladar_frame_test.cpp DEPENDS littoral::ladar)
littoral_test(vessel_test SOURCES vessel/hull_test.cpp vessel/vessel_test.cpp vessel/fleet_test.cpp vessel/autopilot_test.cpp
              vessel/appearance_test.cpp vessel/gridded_water_test.cpp vessel/wake_fleet_test.cpp
              vessel/fleet_puffs_test.cpp
              DEPENDS littoral::vessel)
littoral_test(world_test LOCK dataprep SOURCES world/world_test.cpp data-prep/prep_fixtures.cpp
              DEPENDS littoral::world littoral::dataprep)
littoral_test(output_test SOURCES output/frame_writer_test.cpp output/frame_queue_test.cpp output/frame_check_test.cpp
              output/infrared_tone_test.cpp DEPENDS littoral::output
              OpenImageIO::OpenImageIO)
littoral_test(gl_test SOURCES gl/objects_test.cpp gl/shader_log_test.cpp gl/shader_source_test.cpp DEPENDS littoral::gl)
littoral_test(gl_gltest GL SOURCES gl/context_gltest.cpp gl/shader_program_gltest.cpp
              DEPENDS littoral::gl)
littoral_test(clipmap_extremes_gltest GL SOURCES render/clipmap_extremes_gltest.cpp
              render/support/flat_package.cpp DEPENDS littoral::render littoral::dataprep)
littoral_test(infrared_gltest GL LOCK dataprep SOURCES render/infrared_gltest.cpp data-prep/prep_fixtures.cpp
              DEPENDS littoral::render littoral::dataprep littoral::output)
littoral_test(land_cover_gltest GL LOCK dataprep SOURCES render/land_cover_gltest.cpp
              data-prep/prep_fixtures.cpp
              DEPENDS littoral::render littoral::dataprep littoral::output OpenImageIO::OpenImageIO)
littoral_test(water_gltest GL LOCK dataprep SOURCES render/water_gltest.cpp render/support/flat_package.cpp
              data-prep/prep_fixtures.cpp
              DEPENDS littoral::render littoral::dataprep)
littoral_test(foam_gltest GL LOCK dataprep SOURCES render/foam_gltest.cpp data-prep/prep_fixtures.cpp
              DEPENDS littoral::render littoral::dataprep)
littoral_test(puff_gltest GL LOCK dataprep SOURCES render/puff_gltest.cpp data-prep/prep_fixtures.cpp
              DEPENDS littoral::render littoral::dataprep)
littoral_test(shore_foam_gltest GL LOCK dataprep SOURCES render/shore_foam_gltest.cpp data-prep/prep_fixtures.cpp
              DEPENDS littoral::render littoral::dataprep)
littoral_test(ladar_gltest GL SOURCES render/ladar_gltest.cpp render/support/flat_package.cpp
              DEPENDS littoral::render littoral::dataprep)
littoral_test(clipmap_gltest GL LOCK dataprep SOURCES render/clipmap_renderer_gltest.cpp
              data-prep/prep_fixtures.cpp DEPENDS littoral::render littoral::dataprep
              littoral::output)
littoral_test(render_gltest GL SOURCES render/reference_renderer_gltest.cpp
              render/golden_image_gltest.cpp render/support/golden.cpp
              DEPENDS littoral::render OpenImageIO::OpenImageIO)
# The command line renders, so its tests need GL.
littoral_test(app_test GL SOURCES app/cli_test.cpp app/scenario_test.cpp app/fly_gltest.cpp
              app/plan_passes_gltest.cpp app/points_cli_test.cpp app/lens_gltest.cpp
              DEPENDS littoral::app OpenImageIO::OpenImageIO)
littoral_test(polar_gltest GL LOCK dataprep SOURCES app/polar_gltest.cpp data-prep/prep_fixtures.cpp
              DEPENDS littoral::app littoral::dataprep)
littoral_test(flight_controls_test SOURCES app/flight_controls_test.cpp app/fly_log_test.cpp app/bench_support_test.cpp
              DEPENDS littoral::app)

# The installed binary itself: a misspelled key is exit code 2, names key and line, writes nothing.
add_test(NAME LittoralBinary.MisspelledKeyExitsTwo
         COMMAND ${CMAKE_COMMAND} -DLITTORAL=$<TARGET_FILE:littoral>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/test-output/binary
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/misspelled_key_test.cmake)
set_tests_properties(LittoralBinary.MisspelledKeyExitsTwo PROPERTIES LABELS unit)

# Commands that touch no image load no image library: OpenImageIO comes with the image module
# (core/image_files.hpp), loaded by the first image read or written.
add_test(NAME LittoralBinary.NoImageLibraryAtStart
         COMMAND sh -c "LD_DEBUG=files \"$0\" --version 2>&1 | grep -q 'file=libc.so' && ! LD_DEBUG=files \"$0\" --version 2>&1 | grep -q OpenImageIO"
                 $<TARGET_FILE:littoral>)
set_tests_properties(LittoralBinary.NoImageLibraryAtStart PROPERTIES LABELS unit)

# The binary in a batch: determinism over threads and shards, --resume, SIGTERM, a full disk
# (tests/app/batch_runs_test.sh). They render through GL, so they are labelled "gl".
foreach(case determinism resume interrupt disk-full)
  add_test(NAME LittoralBatch.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/batch_runs_test.sh $<TARGET_FILE:littoral> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/test-output/batch/${case} ${case})
  set_tests_properties(LittoralBatch.${case} PROPERTIES LABELS gl
                       ENVIRONMENT "LITTORAL_SHADER_DIR=${PROJECT_SOURCE_DIR}/shaders")
endforeach()

# The binary over a served package while the server fails: each case starts its own nginx on
# loopback; they share one prepared package (a lock).
foreach(case render-killed render-errors render-slow fly)
  add_test(NAME LittoralStreamFaults.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/stream_faults_test.sh $<TARGET_FILE:littoral> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/test-output/stream-faults/${case} ${case})
  set_tests_properties(LittoralStreamFaults.${case} PROPERTIES LABELS gl RESOURCE_LOCK stream_packages
                       ENVIRONMENT "LITTORAL_SHADER_DIR=${PROJECT_SOURCE_DIR}/shaders")
endforeach()

# The prep tests share package directories within a suite (built once in SetUpTestSuite), and
# CTest runs each test in its own process: they take a lock so that two never run at once.
littoral_test(dataprep_test LOCK dataprep SOURCES data-prep/components_test.cpp data-prep/legend_test.cpp
              data-prep/prep_fixtures.cpp data-prep/prep_test.cpp data-prep/prep_sources_test.cpp data-prep/prep_input_test.cpp
              data-prep/package_reader_test.cpp data-prep/fractal_detail_test.cpp data-prep/height_error_test.cpp
              DEPENDS littoral::dataprep)
add_test(NAME LittoralBinary.PrepBuildsAPackageAndRefusesBadInput
         COMMAND ${CMAKE_COMMAND} -DLITTORAL=$<TARGET_FILE:littoral>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/test-output/prep-binary
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/prep_binary_test.cmake)
set_tests_properties(LittoralBinary.PrepBuildsAPackageAndRefusesBadInput PROPERTIES LABELS unit)

littoral_test(clipmap_test LOCK dataprep SOURCES clipmap/layout_test.cpp clipmap/toroidal_test.cpp
              clipmap/normal_map_test.cpp
              clipmap/culling_test.cpp clipmap/level_focus_test.cpp clipmap/range_error_test.cpp
              clipmap/level_coverage_test.cpp
              clipmap/level_store_test.cpp clipmap/water_layer_test.cpp clipmap/streamer_test.cpp
              data-prep/prep_fixtures.cpp
              DEPENDS littoral::clipmap littoral::dataprep)

littoral_test(emitters_test SOURCES emitters/flight_test.cpp emitters/particle_cloud_test.cpp DEPENDS littoral::emitters)
littoral_test(wake_test SOURCES wake/wave_particles_test.cpp wake/foam_patches_test.cpp
              DEPENDS littoral::wake littoral::ocean)
littoral_test(ocean_test SOURCES ocean/spectrum_test.cpp ocean/sea_state_test.cpp
  ocean/cascade_test.cpp ocean/ocean_surface_test.cpp ocean/field_texels_test.cpp ocean/drawn_relief_test.cpp
  DEPENDS littoral::ocean)
littoral_test(radiometry_test SOURCES radiometry/planck_test.cpp radiometry/fresnel_test.cpp
              radiometry/sea_foam_test.cpp
              radiometry/atmosphere_test.cpp radiometry/sky_map_test.cpp
              radiometry/sky_irradiance_test.cpp
              DEPENDS littoral::radiometry OpenImageIO::OpenImageIO)
littoral_test(lcc_test SOURCES lcc/material_table_test.cpp lcc/infrared_test.cpp lcc/region_texture_test.cpp
              DEPENDS littoral::lcc littoral::dataprep OpenImageIO::OpenImageIO)

# The include structure: no module includes one above it, no components include each other in a
# cycle (scripts/check-layers.py; its self-test proves it catches both).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME LittoralLayers.NoUpwardIncludesAndNoCycles
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME LittoralLayers.CheckerCatchesEachOffence
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers.py --self-test)
set_tests_properties(LittoralLayers.NoUpwardIncludesAndNoCycles LittoralLayers.CheckerCatchesEachOffence
                     PROPERTIES LABELS unit)
