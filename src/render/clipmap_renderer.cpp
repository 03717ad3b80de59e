#include "render/clipmap_renderer.hpp"

#include "clipmap/culling.hpp"
#include "core/check.hpp"
#include "gl/shader_program.hpp"
#include "lcc/material_table.hpp"
#include "render/terrain_pass.hpp"


#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

namespace littoral::render {
namespace {

using Clock = std::chrono::steady_clock;

int positive_mod(std::int64_t value, int modulus) {
  const auto r = static_cast<int>(value % modulus);
  return r < 0 ? r + modulus : r;
}

}  // namespace

ClipmapRenderer::ClipmapRenderer(const package::TerrainPackage& package,
                                 const geo::SceneFrame& frame, int n, int levels, bool with_visual,
                                 bool toroidal)
    : frame_(&frame), layout_(n, levels), store_(package, frame, layout_),
      with_visual_(with_visual), toroidal_(toroidal) {
  std::vector<std::string> defines = {"CLIPMAP 1"};
  if (with_visual) defines.emplace_back("WITH_VISUAL 1");
  if (store_.has_classes()) defines.emplace_back("WITH_CLASSES 1");
  const std::array<gl::ShaderStage, 2> stages{
      gl::ShaderStage{GL_VERTEX_SHADER, "clipmap_terrain.vert"},
      gl::ShaderStage{GL_FRAGMENT_SHADER, "reference_terrain.frag"}};
  program_ = gl::build_program(stages, defines);
  if (with_visual) sky_ = std::make_unique<SkyPass>();
  levels_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(levels_.name(), 1, GL_RGBA32F, n, n, levels);
  glTextureParameteri(levels_.name(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(levels_.name(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  if (store_.has_classes()) {
    classes_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(classes_.name(), 1, GL_R8UI, n, n, levels);
    glTextureParameteri(classes_.name(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(classes_.name(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    if (with_visual) set_class_albedos();
  }
  vertex_array_ = gl::VertexArray::create();
  // Degenerate triangles on the outer ring: vertex side * n + k (see the shader).
  std::vector<GLuint> ring;
  for (GLuint k = 0; k + 2 < static_cast<GLuint>(n); k += 2) {
    for (GLuint side = 0; side < 4; ++side) {
      const GLuint base = side * static_cast<GLuint>(n);
      ring.insert(ring.end(), {base + k, base + k + 1, base + k + 2});
    }
  }
  boundary_count_ = static_cast<GLsizei>(ring.size());
  boundary_indices_ = gl::Buffer::create();
  glNamedBufferStorage(boundary_indices_.name(),
                       static_cast<GLsizeiptr>(ring.size() * sizeof(GLuint)), ring.data(), 0);
}

ClipmapRenderer::GpuMemory ClipmapRenderer::gpu_memory() const {
  const auto texels = static_cast<std::size_t>(layout_.n()) * layout_.n() *
                      static_cast<std::size_t>(layout_.level_count());
  GpuMemory memory;
  memory.texture_bytes = texels * 4 * sizeof(float) + (classes_ ? texels : 0);
  memory.index_bytes = static_cast<std::size_t>(boundary_count_) * sizeof(GLuint);
  for (const auto& [shape, entry] : grids_) {
    memory.index_bytes += static_cast<std::size_t>(entry.second) * sizeof(GLuint);
  }
  return memory;
}

// Visual albedo per material class from the built-in material table (data/materials): a
// negative entry means "no class", and the shader falls back to its height-and-slope albedo.
void ClipmapRenderer::set_class_albedos() {
  std::array<float, 3 * kClassSlots> albedo;
  albedo.fill(-1.0f);
  const lcc::MaterialTable table = lcc::MaterialTable::builtin();
  for (const lcc::MaterialProperties& m : table.all()) {
    const auto slot = static_cast<std::size_t>(m.material);
    for (std::size_t k = 0; k < 3; ++k) albedo[3 * slot + k] = static_cast<float>(m.albedo[k]);
  }
  glProgramUniform3fv(program_.name(), glGetUniformLocation(program_.name(), "class_albedo"),
                      kClassSlots, albedo.data());
}

std::pair<GLuint, GLsizei> ClipmapRenderer::grid_indices(int width, int height) {
  auto& entry = grids_[{width, height}];
  if (!entry.first) {
    std::vector<GLuint> indices;
    indices.reserve(static_cast<std::size_t>(width) * height * 6);
    const auto row = static_cast<GLuint>(width + 1);
    for (GLuint j = 0; j < static_cast<GLuint>(height); ++j) {
      for (GLuint i = 0; i < static_cast<GLuint>(width); ++i) {
        const GLuint v = j * row + i;
        indices.insert(indices.end(), {v, v + 1, v + row + 1, v, v + row + 1, v + row});
      }
    }
    entry.first = gl::Buffer::create();
    glNamedBufferStorage(entry.first.name(),
                         static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                         0);
    entry.second = static_cast<GLsizei>(indices.size());
  }
  return {entry.first.name(), entry.second};
}

// The finest level to draw by the drop_ rule, for the sensor's height above the terrain under it
// (read from the coarsest level).
int ClipmapRenderer::first_level(const SensorView& view) {
  if (drop_ == LevelDrop::kNone) return 0;
  const int coarsest = layout_.level_count() - 1;
  const double s = store_.cell_size_m(coarsest);
  const auto node = [&](double map_m) {
    return static_cast<std::int64_t>(std::llround(store_.viewer_cells(map_m) * store_.cell_size_m(0) / s));
  };
  // The ground under the viewer is read once per coarsest node the viewer is over, not per frame.
  const std::pair<std::int64_t, std::int64_t> at{node(viewer_map_.x), node(viewer_map_.y)};
  if (!ground_node_ || *ground_node_ != at) {
    const clipmap::Texel ground = store_.texel_at(coarsest, at.first, at.second);
    ground_m_ = std::isnan(ground[3]) ? 0.0 : ground[3];
    ground_node_ = at;
  }
  const double height = view.pose.geodetic.height_m - ground_m_;
  const double pixel_rad = view.intrinsics.fov_x_deg * std::numbers::pi / 180.0 /
                           static_cast<double>(view.intrinsics.width_px);
  auto dropped = [&](int level) {
    const double cell = store_.cell_size_m(level);
    return drop_ == LevelDrop::kPixel ? cell < 0.5 * height * pixel_rad
                                      : (layout_.n() - 1) * cell < 2.5 * height;
  };
  int first = 0;
  while (first < coarsest && dropped(first)) ++first;
  return first;
}

void ClipmapRenderer::update_levels(const SensorView& view) {
  const LocalPosition map = frame_->to_local(frame_->enu_to_geodetic(view.pose.position_enu));
  viewer_map_ = {map.x_m, map.y_m};
  timings_.first_level = first_level(view);
  const std::uint64_t before = store_.counters().texels_uploaded;
  for (const clipmap::TexelUpload& upload :
       store_.update(map.x_m, map.y_m, toroidal_, timings_.first_level)) {
    glTextureSubImage3D(levels_.name(), 0, upload.rect.x, upload.rect.y, upload.level,
                        upload.rect.width, upload.rect.height, 1, GL_RGBA, GL_FLOAT,
                        upload.texels.data());
    if (!upload.classes.empty()) {
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of bytes
      glTextureSubImage3D(classes_.name(), 0, upload.rect.x, upload.rect.y, upload.level,
                          upload.rect.width, upload.rect.height, 1, GL_RED_INTEGER,
                          GL_UNSIGNED_BYTE, upload.classes.data());
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
  }
  timings_.texels_uploaded = store_.counters().texels_uploaded - before;
}

void ClipmapRenderer::draw_levels(const SensorView& view) {
  const glm::dvec3& camera_enu = view.pose.position_enu;
  const glm::dmat4 view_projection =
      geo::camera_relative_view_projection(view.intrinsics, view.pose, view.near_m);
  const GLuint program = program_.name();
  const auto location = [&](const char* name) { return glGetUniformLocation(program, name); };
  const int n = layout_.n();
  glUniform1i(location("n"), n);
  glUniform1f(location("camera_up_m"), static_cast<float>(camera_enu.z));
  glUniform1f(location("blend_width"), static_cast<float>(std::max(1, n / 10)));
  glBindTextureUnit(0, levels_.name());
  if (classes_) glBindTextureUnit(1, classes_.name());
  glBindVertexArray(vertex_array_.name());
  timings_.triangles = 0;
  timings_.regions_drawn = timings_.regions_culled = 0;
  const auto levels = layout_.levels_around(store_.viewer_cells(viewer_map_.x),
                                            store_.viewer_cells(viewer_map_.y), timings_.first_level);
  const double half_cell = 0.5 * store_.cell_size_m(0);
  for (const clipmap::LevelLayout& level : levels) {
    const double s = store_.cell_size_m(level.level);
    glUniform1i(location("level"), level.level);
    glUniform1i(location("coarsest"), level.level + 1 == layout_.level_count());
    glUniform2i(location("origin_mod_2n"), positive_mod(level.origin.x, 2 * n),
                positive_mod(level.origin.y, 2 * n));
    glUniform2f(location("origin_rel_m"),
                static_cast<float>(static_cast<double>(level.origin.x) * s - camera_enu.x),
                static_cast<float>(static_cast<double>(level.origin.y) * s - camera_enu.y));
    glUniform1f(location("cell_m"), static_cast<float>(s));
    glUniform2f(location("viewer_cells"),
                static_cast<float>((viewer_map_.x - half_cell) / s -
                                   static_cast<double>(level.origin.x)),
                static_cast<float>((viewer_map_.y - half_cell) / s -
                                   static_cast<double>(level.origin.y)));
    glUniform1i(location("boundary"), 0);
    const bool blends = level.level + 1 < layout_.level_count();
    const clipmap::DeltaBounds bounds =
        blends ? clipmap::merged(store_.delta_bounds(level.level), store_.delta_bounds(level.level + 1))
               : store_.delta_bounds(level.level);
    for (const clipmap::Region& region : level.regions) {
      if (culling_ && (!bounds.any || clipmap::outside_frustum(
                                          view_projection, clipmap::region_box(
                                                               level, region, s, camera_enu, bounds)))) {
        ++timings_.regions_culled;
        continue;
      }
      ++timings_.regions_drawn;
      const auto [indices, count] = grid_indices(region.width, region.height);
      glVertexArrayElementBuffer(vertex_array_.name(), indices);
      glUniform2i(location("region"), region.x, region.y);
      glUniform1i(location("region_width"), region.width);
      glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
      timings_.triangles += static_cast<std::size_t>(count / 3);
    }
    if (level.level + 1 < layout_.level_count()) {
      glUniform1i(location("boundary"), 1);
      glVertexArrayElementBuffer(vertex_array_.name(), boundary_indices_.name());
      glDrawElements(GL_TRIANGLES, boundary_count_, GL_UNSIGNED_INT, nullptr);
      timings_.triangles += static_cast<std::size_t>(boundary_count_ / 3);
    }
  }
}

output::FrameImages ClipmapRenderer::render(const SensorView& view, const Lighting& lighting) {
  auto start = Clock::now();
  update_levels(view);
  timings_.update_ms = milliseconds_since(start);

  start = Clock::now();
  begin_terrain_pass(targets_, sky_.get(), program_, view, lighting);
  draw_levels(view);
  FrameTimings frame;
  output::FrameImages images = end_terrain_pass(targets_, with_visual_, view.read_surface, start, frame);
  timings_.draw_ms = frame.draw_ms;
  timings_.read_back_ms = frame.read_back_ms;
  return images;
}

}  // namespace littoral::render
