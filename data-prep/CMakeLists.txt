# data-prep: DEM and land-cover rasters into terrain packages (`littoral prep`).
file(GLOB LEGEND_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/data/legends/*.csv")
list(SORT LEGEND_FILES)
set(LEGEND_ENTRIES "")
set(LEGEND_NAMES "")
list(LENGTH LEGEND_FILES LEGEND_COUNT)
foreach(file IN LISTS LEGEND_FILES)
  get_filename_component(name "${file}" NAME_WE)
  file(READ "${file}" text)
  string(APPEND LEGEND_ENTRIES "    {\"${name}\", R\"LEGEND(${text})LEGEND\"},\n")
  string(APPEND LEGEND_NAMES "\"${name}\", ")
endforeach()
configure_file(builtin_legends.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/builtin_legends.cpp" @ONLY)

add_library(littoral_dataprep STATIC
  components.cpp fractal_detail.cpp height_error.cpp legend.cpp progress.cpp prep_grid.cpp prep_passes.cpp prep.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/builtin_legends.cpp")
add_library(littoral::dataprep ALIAS littoral_dataprep)
target_include_directories(littoral_dataprep PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(littoral_dataprep PUBLIC littoral::package littoral::terrain littoral::geo
                      littoral::core GDAL::GDAL nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
littoral_apply_warnings(littoral_dataprep)
