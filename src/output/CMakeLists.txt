littoral_module(output
  SOURCES atomic_files.cpp frame_check.cpp frame_queue.cpp colormap.cpp display_image.cpp file_names.cpp frame_reader.cpp frame_writer.cpp infrared_tone.cpp lens_remap.cpp
          range_statistics.cpp radiant_intensity.cpp
  DEPENDS littoral::core littoral::geo littoral::ladar nlohmann_json::nlohmann_json)
