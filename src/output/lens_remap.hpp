#pragma once
// A distorted sensor's frame from the pinhole frame drawn through its lens base
// (geo/sensor_pose.hpp, lens_base_intrinsics): each pixel of the lens takes every channel of the
// base pixel nearest its undistorted ray (geo/lens_distortion.hpp), so ranges, classes and
// normals stay values the scene has (no blend across an edge). The base has the lens's focal
// length: at the image centre one base pixel a lens pixel; where barrel distortion compresses
// the image, several base pixels fall in one lens pixel and the nearest is kept. Plain C++.

#include "geo/sensor_pose.hpp"
#include "output/frame_images.hpp"

namespace littoral::output {

FrameImages remap_through_lens(const FrameImages& base_images, const geo::PinholeIntrinsics& base,
                               const geo::PinholeIntrinsics& lens);

}  // namespace littoral::output
