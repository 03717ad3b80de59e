#pragma once
// The off-screen targets of one sensor frame: a linear RGBA32F visual attachment, an R32F range
// attachment, two RGBA32F G-buffer attachments for the ladar and IR passes (surface: unit normal
// in ENU and the material class code; blend: the land cover's second class, its weight and both
// classes' region variations, lcc/surface_blend.hpp) and a 32-bit float depth buffer (reversed
// Z), with read-back into FrameImages.

#include "gl/objects.hpp"
#include "output/frame_images.hpp"

namespace littoral::render {

class FrameTargets {
 public:
  FrameTargets() = default;
  // Reallocates only when the size changes.
  void ensure_size(int width_px, int height_px);
  void bind_and_clear();
  // Reads back the attachments; range values below zero (the clear value) become NaN. The
  // surface of pixels where nothing is seen is (0, 0, 1, 255), their blend (255, 0, 0, 0).
  // With `with_veil`, the veils too (their range divided by the coverage: NaN where none).
  output::FrameImages read_back(bool with_visual, bool with_surface, bool with_veil = false) const;
  // The opaque passes' colour attachments as draw buffers (the terrain shaders write them all).
  static void draw_to_all(GLuint framebuffer);
  // The visual and veil attachments as draw buffers 0, 4 and 5 (the puffs pass).
  static void draw_to_veil(GLuint framebuffer);

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint framebuffer() const { return framebuffer_.name(); }

 private:
  int width_ = 0;
  int height_ = 0;
  gl::Framebuffer framebuffer_;
  gl::Texture visual_;
  gl::Texture range_;
  gl::Texture surface_;
  gl::Texture blend_;
  gl::Texture veil_;
  gl::Texture veil_range_;
  gl::Texture depth_;
};

}  // namespace littoral::render
