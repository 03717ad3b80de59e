#include "render/water_pass.hpp"

#include "core/check.hpp"
#include "core/parallel.hpp"
#include "gl/shader_program.hpp"
#include "ocean/drawn_relief.hpp"
#include "ocean/field_texels.hpp"
#include "ocean/slopes.hpp"
#include "radiometry/fresnel.hpp"
#include "render/view_uniforms.hpp"
#include "vessel/fleet.hpp"
#include "wake/foam_patches.hpp"
#include "wake/wave_particles.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace littoral::render {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kMaxCascades = 4;  // shaders/sea_waves.glsl
constexpr int kMaxBands = 7;

gl::Texture field_array(GLenum format, int n, int layers, int mips) {
  gl::Texture texture = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(texture.name(), mips, format, n, n, layers);
  glTextureParameteri(texture.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(texture.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texture.name(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(texture.name(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  return texture;
}

}  // namespace

float water_culling_reach_m(const ocean::OceanSurface& ocean) {
  const double hs = ocean.band_significant_height(0);
  return static_cast<float>((1.0 + 2.0 * ocean.config().choppiness) * hs + 1.0);
}

WaterPass::WaterPass(clipmap::LevelSet& levels, ClipmapGeometry& geometry, world::World& world,
                     bool with_visual)
    : levels_(&levels),
      geometry_(&geometry),
      world_(&world),
      ocean_(world.ocean()),
      with_visual_(with_visual) {
  LITTORAL_CHECK(levels.has_water() && ocean_ != nullptr, "a level set with a water layer, an ocean");
  const ocean::OceanConfig& ocean = ocean_->config();
  LITTORAL_CHECK(ocean.cascades <= kMaxCascades, "at most 4 ocean cascades");
  LITTORAL_CHECK(static_cast<int>(ocean_->bands().size()) <= kMaxBands, "at most 6 depth bands");
  std::vector<std::string> defines;
  if (with_visual) defines.emplace_back("WITH_VISUAL 1");
  const std::array<gl::ShaderStage, 2> stages{
      gl::ShaderStage{GL_VERTEX_SHADER, "clipmap_water.vert"},
      gl::ShaderStage{GL_FRAGMENT_SHADER, "water.frag"}};
  program_ = gl::build_program(stages, defines);
  const int n = levels.layout().n();
  levels_texture_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(levels_texture_.name(), 1, GL_RGBA32F, n, n, levels.layout().level_count());
  glTextureParameteri(levels_texture_.name(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(levels_texture_.name(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  const int fft = ocean.n;
  const int layers = static_cast<int>(ocean_->bands().size()) * ocean.cascades;
  field_mip_levels_ = ocean::mip_level_count(fft);
  range_step_cell_m_ = ocean::range_step_cell_m(ocean.sea);
  displacement_ = field_array(GL_RGBA32F, fft, layers, field_mip_levels_);
  wake_levels_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(wake_levels_.name(), 1, GL_RGBA32F, n, n, levels.layout().level_count());
  glTextureParameteri(wake_levels_.name(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(wake_levels_.name(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  slopes_ = field_array(GL_RG32F, fft, layers, field_mip_levels_);

  // Fixed uniforms: bands, the Fresnel table, the glint's sub-grid slopes, the shore foam, the
  // foam's albedo.
  const GLuint p = program_.name();
  const auto location = [&](const char* name) { return glGetUniformLocation(p, name); };
  std::array<float, kMaxBands> depths{};
  for (std::size_t b = 0; b < ocean_->bands().size(); ++b) {
    depths[b] = static_cast<float>(std::min(ocean_->bands()[b], 1.0e6));
  }
  glProgramUniform1i(p, location("cascades"), ocean.cascades);
  glProgramUniform1i(p, location("bands"), static_cast<int>(ocean_->bands().size()));
  glProgramUniform1fv(p, location("band_depth_m"), kMaxBands, depths.data());
  const radiometry::FresnelTable fresnel(radiometry::water_refractive_index(0.55e-6));
  std::array<float, 33> table{};
  for (std::size_t i = 0; i < table.size(); ++i) {
    table[i] = static_cast<float>(fresnel.reflectance(static_cast<double>(i) / 32.0));
  }
  glProgramUniform1fv(p, location("fresnel"), 33, table.data());
  const double unresolved = ocean::cox_munk_slope_variance(ocean.sea.wind_speed_mps) -
                            ocean::resolved_slope_variance(*ocean_);
  glProgramUniform1f(p, location("glint_variance"), static_cast<float>(std::max(unresolved, 2.0e-3)));
  const double hs = ocean_->band_significant_height(0);
  glProgramUniform1f(p, location("shore_foam_depth_m"),
                     ocean.foam ? static_cast<float>(0.25 * hs) : 0.0f);
  const lcc::MaterialProperties& foam = world.appearance().materials[lcc::Material::kSeaFoam];
  glProgramUniform3f(p, location("foam_albedo"), static_cast<float>(foam.albedo[0]),
                     static_cast<float>(foam.albedo[1]), static_cast<float>(foam.albedo[2]));
}

std::size_t WaterPass::gpu_bytes() const {
  const auto n = static_cast<std::size_t>(levels_->layout().n());
  const auto fft = static_cast<std::size_t>(ocean_->config().n);
  const std::size_t layers = ocean_->bands().size() * static_cast<std::size_t>(ocean_->config().cascades);
  const std::size_t field_texels = fft * fft * layers * 4 / 3;  // with mipmaps
  return n * n * static_cast<std::size_t>(levels_->layout().level_count()) * (16 + 16) + field_texels * (16 + 8);
}

// The cascades' fields at the ocean's time into the field arrays, once per distinct time (every
// sensor of a frame shares it): displacement, height and foam (the deep-water cascades' foam
// coverage, the world's), and the slopes.
void WaterPass::upload_fields() {
  const auto start = Clock::now();
  const int cascades = ocean_->config().cascades;
  const auto layers =
      static_cast<std::size_t>(ocean_->bands().size()) * static_cast<std::size_t>(cascades);
  // Every layer's texels and mip chain (ocean/field_texels.hpp): the world's, built while the
  // last frame drew when the sea was evaluated ahead, else now on the threads.
  const std::vector<ocean::FieldTexels>& texels = world_->field_texels();
  LITTORAL_CHECK(texels.size() == layers,
                 "the world's field texels, a plane set per band and cascade");
  for (std::size_t layer = 0; layer < layers; ++layer) {
    const ocean::FieldTexels& t = texels[layer];
    LITTORAL_CHECK(t.levels == field_mip_levels_, "a field's mip chain as long as its texture's");
    for (int level = 0; level < t.levels; ++level) {
      const int side = t.n >> level;
      const auto z = static_cast<GLint>(layer);
      glTextureSubImage3D(displacement_.name(), level, 0, 0, z, side, side, 1, GL_RGBA, GL_FLOAT,
                          t.displacement.data() + ocean::mip_offset(t.n, 4, level));
      glTextureSubImage3D(slopes_.name(), level, 0, 0, z, side, side, 1, GL_RG, GL_FLOAT,
                          t.slopes.data() + ocean::mip_offset(t.n, 2, level));
    }
  }
  timings_.fields_ms = milliseconds_since(start);
  fields_time_ = ocean_->time();
}

// The wakes at the fleet's last physics step, at each vertex of every level their discs (and
// their foam's) touch: the vertex's lattice point (the level's origin at this viewer plus its
// index, in cells) is the undisplaced point the waves move, where the fleet's query adds the wake
// too; the foam there rides with the water to the displaced vertex, as floating foam does. Levels
// the wakes do not reach are masked off, not cleared.
void WaterPass::upload_wakes() {
  const auto start = Clock::now();
  wake_level_mask_ = 0;
  timings_.wake_vertices = 0;
  const vessel::Fleet* fleet = world_->fleet();
  const wake::WaveParticles* wakes = fleet ? fleet->wakes() : nullptr;
  const wake::FoamPatches* foam = fleet ? fleet->foam() : nullptr;
  const wake::WakeBounds b = wakes == nullptr ? wake::WakeBounds{}
                             : merged(wakes->bounds(), foam ? foam->bounds() : wake::WakeBounds{});
  if (b.empty()) {
    timings_.wakes_ms = milliseconds_since(start);
    return;
  }
  const clipmap::LevelStore& store = levels_->water_store();
  const glm::dvec2& viewer = levels_->last_update().centre_map;
  const int n = levels_->layout().n();
  const std::vector<clipmap::Int2> origins =
      levels_->layout().origins_around(store.viewer_cells(viewer.x), store.viewer_cells(viewer.y));
  for (int level = timings_.first_level; level < levels_->layout().level_count(); ++level) {
    const double s = store.cell_size_m(level);
    const clipmap::Int2 origin = origins.at(static_cast<std::size_t>(level));
    const double x0 = static_cast<double>(origin.x) * s + store.lattice_offset_m();
    const double y0 = static_cast<double>(origin.y) * s + store.lattice_offset_m();
    const int i0 = std::max(0, static_cast<int>(std::ceil((b.x0 - x0) / s)));
    const int i1 = std::min(n - 1, static_cast<int>(std::floor((b.x1 - x0) / s)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((b.y0 - y0) / s)));
    const int j1 = std::min(n - 1, static_cast<int>(std::floor((b.y1 - y0) / s)));
    if (i0 > i1 || j0 > j1) continue;
    wake_staging_.assign(static_cast<std::size_t>(n) * n * 4, 0.0f);
    // Rows on the process's threads (each texel written once: the same bytes for any count).
    parallel_for(static_cast<std::size_t>(j1 - j0 + 1), [&](std::size_t row) {
      const int j = j0 + static_cast<int>(row);
      for (int i = i0; i <= i1; ++i) {
        const wake::WakeSample w = wakes->at(x0 + i * s, y0 + j * s);
        float* texel = &wake_staging_[(static_cast<std::size_t>(j) * n + i) * 4];
        texel[0] = static_cast<float>(w.height_m);
        texel[1] = static_cast<float>(w.slope_x);
        texel[2] = static_cast<float>(w.slope_y);
        texel[3] = foam ? static_cast<float>(foam->coverage(x0 + i * s, y0 + j * s)) : 0.0f;
      }
    });
    timings_.wake_vertices += static_cast<std::uint64_t>(i1 - i0 + 1) * static_cast<std::uint64_t>(j1 - j0 + 1);
    glTextureSubImage3D(wake_levels_.name(), 0, 0, 0, level, n, n, 1, GL_RGBA, GL_FLOAT, wake_staging_.data());
    wake_level_mask_ |= 1u << static_cast<unsigned>(level);
  }
  timings_.wakes_ms = milliseconds_since(start);
}

// Patch coordinates of the level's origin vertex, wrapped in double: sample (i, j) of a cascade
// lies at (i, j) L / N in the scene frame, i.e. at texture coordinate (x / L + 0.5 / N).
void WaterPass::set_level_uniforms(int level) {
  const GLuint p = program_.name();
  const clipmap::LevelStore& store = levels_->water_store();
  const glm::dvec2& viewer = levels_->last_update().centre_map;
  const double s = store.cell_size_m(level);
  // The level's origin at this viewer (the store's own lags when the levels stream).
  const clipmap::Int2 origin = levels_->layout()
                                   .origins_around(store.viewer_cells(viewer.x), store.viewer_cells(viewer.y))
                                   .at(static_cast<std::size_t>(level));
  std::array<float, 2 * kMaxCascades> origin_uv{};
  std::array<float, kMaxCascades> cell_uv{}, texels_per_cell{};
  for (std::size_t c = 0; c < ocean_->specs().size(); ++c) {
    const ocean::CascadeSpec& spec = ocean_->specs()[c];
    const double half_texel = 0.5 / spec.n;
    const double u = (static_cast<double>(origin.x) * s + store.lattice_offset_m()) / spec.patch_m;
    const double v = (static_cast<double>(origin.y) * s + store.lattice_offset_m()) / spec.patch_m;
    origin_uv[2 * c] = static_cast<float>(u - std::floor(u) + half_texel);
    origin_uv[2 * c + 1] = static_cast<float>(v - std::floor(v) + half_texel);
    cell_uv[c] = static_cast<float>(s / spec.patch_m);
    texels_per_cell[c] = static_cast<float>(s * spec.n / spec.patch_m);
  }
  glUniform2fv(glGetUniformLocation(p, "origin_uv"), kMaxCascades, origin_uv.data());
  glUniform1fv(glGetUniformLocation(p, "cell_uv"), kMaxCascades, cell_uv.data());
  glUniform1fv(glGetUniformLocation(p, "texels_per_cell"), kMaxCascades, texels_per_cell.data());
  // Cells too coarse to carry the waves' relief: water.frag steps each pixel's range to the
  // surface its vertices' linear interpolation flattens.
  glUniform1i(glGetUniformLocation(p, "refine_range"), s > range_step_cell_m_ ? 1 : 0);
}

void WaterPass::prepare(const SensorView& view) {
  auto start = Clock::now();
  const clipmap::LevelSetUpdate& update = levels_->last_update();
  timings_.first_level = update.water_first;
  timings_.detail_lowered = update.water_lowered;
  std::uint64_t texels = 0;
  for (const clipmap::TexelUpload& upload : update.water.uploads) {
    texels += upload.texels.size();
    upload_texels(levels_texture_.name(), upload);
  }
  timings_.texels_uploaded = texels;
  timings_.levels_ms = milliseconds_since(start);
  timings_.fields_ms = 0.0;
  LITTORAL_CHECK(ocean_->complete() && ocean_->time() == view.time_s,
                 "the world's ocean evaluated at the frame's time");
  if (!fields_time_ || *fields_time_ != ocean_->time()) upload_fields();
  upload_wakes();
}

void WaterPass::draw(const SensorView& view, const Lighting& lighting) {
  const auto start = Clock::now();
  const GLuint p = program_.name();
  use_view_program(p, view, lighting);
  glBindTextureUnit(0, levels_texture_.name());
  glBindTextureUnit(2, displacement_.name());
  glBindTextureUnit(3, slopes_.name());
  glBindTextureUnit(4, wake_levels_.name());
  glUniform1ui(glGetUniformLocation(p, "wake_level_mask"), wake_level_mask_);
  const glm::dmat4 view_projection =
      geo::camera_relative_view_projection(view.intrinsics, view.pose, view.near_m);
  const clipmap::LevelSet& set = *levels_;
  // No culling function when culling is off: the regions are drawn whole.
  ClipmapGeometry::Culled culled;
  if (set.options().culling)
    culled = [&](const clipmap::LevelLayout& level, const clipmap::Region& region) {
      return set.culled(clipmap::LevelSet::Layer::kWater, view_projection, view.pose.position_enu,
                        level.level, level, region);
    };
  timings_.draw = geometry_->draw(p, set.layout(), set.water_store(), set.last_update().centre_map,
                                  timings_.first_level, view, culled,
                                  [this](int level) { set_level_uniforms(level); });
  timings_.draw_ms = milliseconds_since(start);
}

}  // namespace littoral::render
