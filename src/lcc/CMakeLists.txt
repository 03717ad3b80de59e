# Land cover (no GL): the material table per sensor mode, the infrared images and the tileable
# regions. The built-in table is
# data/materials/materials.csv, compiled in.
file(READ "${PROJECT_SOURCE_DIR}/data/materials/materials.csv" MATERIALS_CSV)
configure_file(builtin_materials.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/builtin_materials.cpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${PROJECT_SOURCE_DIR}/data/materials/materials.csv")
littoral_module(lcc
  SOURCES material_class.cpp material_table.cpp infrared.cpp region_texture.cpp
          "${CMAKE_CURRENT_BINARY_DIR}/builtin_materials.cpp"
  DEPENDS littoral::core littoral::geo littoral::radiometry glm::glm)
