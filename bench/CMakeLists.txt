find_package(benchmark CONFIG REQUIRED)
add_executable(bench_reference_renderer reference_renderer_bench.cpp)
target_link_libraries(bench_reference_renderer PRIVATE littoral::app littoral::render benchmark::benchmark)
target_compile_definitions(bench_reference_renderer PRIVATE
  LITTORAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
littoral_apply_warnings(bench_reference_renderer)

add_executable(bench_clipmap clipmap_bench.cpp)
target_link_libraries(bench_clipmap PRIVATE littoral::app littoral::render littoral::dataprep)
target_compile_definitions(bench_clipmap PRIVATE LITTORAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
littoral_apply_warnings(bench_clipmap)

add_executable(bench_ocean ocean_bench.cpp)
target_link_libraries(bench_ocean PRIVATE littoral::ocean)
littoral_apply_warnings(bench_ocean)

add_executable(bench_ladar ladar_bench.cpp)
target_link_libraries(bench_ladar PRIVATE littoral::app littoral::render littoral::dataprep)
target_compile_definitions(bench_ladar PRIVATE LITTORAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
littoral_apply_warnings(bench_ladar)

add_executable(bench_vessel vessel_bench.cpp)
target_link_libraries(bench_vessel PRIVATE littoral::vessel)
littoral_apply_warnings(bench_vessel)

add_executable(bench_wake wake_bench.cpp)
target_link_libraries(bench_wake PRIVATE littoral::vessel littoral::wake)
littoral_apply_warnings(bench_wake)

add_executable(bench_points points_bench.cpp)
target_link_libraries(bench_points PRIVATE littoral::points littoral::output)
littoral_apply_warnings(bench_points)

add_executable(bench_sky_irradiance sky_irradiance_bench.cpp)
target_link_libraries(bench_sky_irradiance PRIVATE littoral::radiometry)
littoral_apply_warnings(bench_sky_irradiance)
