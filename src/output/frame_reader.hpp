#pragma once
// Reads back the ladar layer of a frame's EXR (frame_writer.hpp) for tools that work on frames
// rendered earlier (`littoral points`). Throws InputError naming the file when it cannot be read
// or lacks a ladar channel.

#include "ladar/ladar_images.hpp"

#include <filesystem>

namespace littoral::output {

struct LadarFrame {
  int width = 0;
  int height = 0;
  ladar::LadarImages images;
};

LadarFrame read_ladar_exr(const std::filesystem::path& path);

}  // namespace littoral::output
