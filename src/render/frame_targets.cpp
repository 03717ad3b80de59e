#include "render/frame_targets.hpp"

#include "core/error.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace littoral::render {
namespace {

gl::Texture make_texture(GLenum format, int width, int height) {
  gl::Texture texture = gl::Texture::create(GL_TEXTURE_2D);
  glTextureStorage2D(texture.name(), 1, format, width, height);
  return texture;
}

// Rows from OpenGL's bottom-up order to top-down.
template <typename T>
void flip_rows(std::vector<T>& pixels, int width, int height, int channels) {
  const std::size_t row = static_cast<std::size_t>(width) * channels;
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row),
                     pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
  }
}

}  // namespace

void FrameTargets::ensure_size(int width_px, int height_px) {
  if (framebuffer_ && width_px == width_ && height_px == height_) return;
  width_ = width_px;
  height_ = height_px;
  framebuffer_ = gl::Framebuffer::create();
  visual_ = make_texture(GL_RGBA32F, width_, height_);
  range_ = make_texture(GL_R32F, width_, height_);
  surface_ = make_texture(GL_RGBA32F, width_, height_);
  blend_ = make_texture(GL_RGBA32F, width_, height_);
  veil_ = make_texture(GL_RGBA32F, width_, height_);
  veil_range_ = make_texture(GL_R32F, width_, height_);
  depth_ = make_texture(GL_DEPTH_COMPONENT32F, width_, height_);
  glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT0, visual_.name(), 0);
  glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT1, range_.name(), 0);
  glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT2, surface_.name(), 0);
  glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT3, blend_.name(), 0);
  glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT4, veil_.name(), 0);
  glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT5, veil_range_.name(), 0);
  glNamedFramebufferTexture(framebuffer_.name(), GL_DEPTH_ATTACHMENT, depth_.name(), 0);
  const GLenum status = glCheckNamedFramebufferStatus(framebuffer_.name(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RuntimeFailure("frame targets of " + std::to_string(width_) + " x " +
                         std::to_string(height_) + " px are incomplete (status " +
                         std::to_string(status) + ")");
  }
}

void FrameTargets::bind_and_clear() {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.name());
  glViewport(0, 0, width_, height_);
  const GLenum every[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                          GL_COLOR_ATTACHMENT3, GL_COLOR_ATTACHMENT4, GL_COLOR_ATTACHMENT5};
  glNamedFramebufferDrawBuffers(framebuffer_.name(), 6, every);
  const float no_visual[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const float no_range[4] = {-1.0f, 0.0f, 0.0f, 0.0f};
  const float no_surface[4] = {0.0f, 0.0f, 1.0f, 255.0f};
  const float no_blend[4] = {255.0f, 0.0f, 0.0f, 0.0f};
  const float far_depth = 0.0f;  // reversed Z
  glClearNamedFramebufferfv(framebuffer_.name(), GL_COLOR, 0, no_visual);
  glClearNamedFramebufferfv(framebuffer_.name(), GL_COLOR, 1, no_range);
  glClearNamedFramebufferfv(framebuffer_.name(), GL_COLOR, 2, no_surface);
  glClearNamedFramebufferfv(framebuffer_.name(), GL_COLOR, 3, no_blend);
  glClearNamedFramebufferfv(framebuffer_.name(), GL_COLOR, 4, no_visual);
  glClearNamedFramebufferfv(framebuffer_.name(), GL_COLOR, 5, no_visual);
  glClearNamedFramebufferfv(framebuffer_.name(), GL_DEPTH, 0, &far_depth);
  draw_to_all(framebuffer_.name());
}

void FrameTargets::draw_to_veil(GLuint framebuffer) {
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE, GL_NONE, GL_COLOR_ATTACHMENT4,
                            GL_COLOR_ATTACHMENT5};
  glNamedFramebufferDrawBuffers(framebuffer, 6, buffers);
}

void FrameTargets::draw_to_all(GLuint framebuffer) {
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                            GL_COLOR_ATTACHMENT3};
  glNamedFramebufferDrawBuffers(framebuffer, 4, buffers);
}

output::FrameImages FrameTargets::read_back(bool with_visual, bool with_surface, bool with_veil) const {
  output::FrameImages images;
  images.width = width_;
  images.height = height_;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  images.range_m.resize(images.pixel_count());
  glGetTextureImage(range_.name(), 0, GL_RED, GL_FLOAT,
                    static_cast<GLsizei>(images.range_m.size() * sizeof(float)),
                    images.range_m.data());
  for (float& range : images.range_m) {
    if (range < 0.0f) range = std::numeric_limits<float>::quiet_NaN();
  }
  flip_rows(images.range_m, width_, height_, 1);
  if (with_visual) {
    images.visual_rgb.resize(images.pixel_count() * 3);
    glGetTextureImage(visual_.name(), 0, GL_RGB, GL_FLOAT,
                      static_cast<GLsizei>(images.visual_rgb.size() * sizeof(float)),
                      images.visual_rgb.data());
    flip_rows(images.visual_rgb, width_, height_, 3);
  }
  if (with_surface) {
    images.surface.resize(images.pixel_count() * 4);
    glGetTextureImage(surface_.name(), 0, GL_RGBA, GL_FLOAT,
                      static_cast<GLsizei>(images.surface.size() * sizeof(float)),
                      images.surface.data());
    flip_rows(images.surface, width_, height_, 4);
    images.blend.resize(images.pixel_count() * 4);
    glGetTextureImage(blend_.name(), 0, GL_RGBA, GL_FLOAT,
                      static_cast<GLsizei>(images.blend.size() * sizeof(float)), images.blend.data());
    flip_rows(images.blend, width_, height_, 4);
  }
  if (with_veil) {
    images.veil.resize(images.pixel_count() * 4);
    glGetTextureImage(veil_.name(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(images.veil.size() * sizeof(float)),
                      images.veil.data());
    flip_rows(images.veil, width_, height_, 4);
    images.veil_range_m.resize(images.pixel_count());
    glGetTextureImage(veil_range_.name(), 0, GL_RED, GL_FLOAT,
                      static_cast<GLsizei>(images.veil_range_m.size() * sizeof(float)), images.veil_range_m.data());
    flip_rows(images.veil_range_m, width_, height_, 1);
    for (std::size_t p = 0; p < images.pixel_count(); ++p) {
      const float coverage = images.veil[4 * p + 3];
      images.veil_range_m[p] = coverage > 0.0f ? images.veil_range_m[p] / coverage
                                               : std::numeric_limits<float>::quiet_NaN();
    }
  }
  return images;
}

}  // namespace littoral::render
