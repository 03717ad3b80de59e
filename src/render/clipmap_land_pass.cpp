#include "render/clipmap_land_pass.hpp"

#include "core/check.hpp"
#include "gl/shader_program.hpp"
#include "lcc/material_table.hpp"
#include "render/land_cover_splat.hpp"
#include "render/view_uniforms.hpp"

#include <array>

namespace littoral::render {

ClipmapLandPass::ClipmapLandPass(clipmap::LevelSet& levels, ClipmapGeometry& geometry, bool with_visual)
    : levels_(&levels), geometry_(&geometry), with_visual_(with_visual) {
  LITTORAL_CHECK(levels.has_land(), "a level set with a land layer");
  const int n = levels.land_layout().n(), count = levels.land_layout().level_count();
  elevation_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(elevation_.name(), 1, GL_RGBA32F, n, n, count);
  glTextureParameteri(elevation_.name(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(elevation_.name(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  // The normal maps: 2n x 2n texels a level, filtered; repeat wrapping is the toroidal addressing.
  normals_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(normals_.name(), 1, GL_RG16_SNORM, 2 * n, 2 * n, count);
  glTextureParameteri(normals_.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(normals_.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (levels.land_store().has_classes()) {
    classes_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(classes_.name(), 1, GL_R8UI, n, n, count);
    glTextureParameteri(classes_.name(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(classes_.name(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  build_program();
}

ClipmapLandPass::~ClipmapLandPass() = default;

void ClipmapLandPass::build_program() {
  std::vector<std::string> defines = {"CLIPMAP 1"};
  if (with_visual_) defines.emplace_back("WITH_VISUAL 1");
  if (classes_) defines.emplace_back("WITH_CLASSES 1");
  if (splat_) defines.emplace_back("SPLAT 1");
  const std::array<gl::ShaderStage, 2> stages{
      gl::ShaderStage{GL_VERTEX_SHADER, "clipmap_terrain.vert"},
      gl::ShaderStage{GL_FRAGMENT_SHADER, "reference_terrain.frag"}};
  program_ = gl::build_program(stages, defines);
  if (with_visual_ && classes_) set_class_albedos();
}

void ClipmapLandPass::enable_splatting(const SplatOptions& options) {
  if (!classes_) return;  // no land cover: nothing to splat
  splat_ = std::make_unique<LandCoverSplat>(lcc::MaterialTable::builtin(), options, with_visual_);
  build_program();
}

std::size_t ClipmapLandPass::level_texture_bytes() const {
  return clipmap::level_texture_bytes(levels_->land_layout().n(), static_cast<bool>(classes_));
}

std::size_t ClipmapLandPass::gpu_bytes() const {
  return level_texture_bytes() * static_cast<std::size_t>(levels_->land_layout().level_count()) +
         (splat_ ? splat_->gpu_bytes() : 0);
}

// Visual albedo per material class from the built-in material table (data/materials): a
// negative entry means "no class", and the shader falls back to its height-and-slope albedo.
void ClipmapLandPass::set_class_albedos() {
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

void ClipmapLandPass::prepare(const SensorView&) {
  const clipmap::LevelSetUpdate& update = levels_->last_update();
  stats_.first_level = update.land_first;
  stats_.upload_bytes = update.land.bytes;
  std::uint64_t texels = 0;
  for (const clipmap::TexelUpload& upload : update.land.uploads) {
    texels += upload.texels.size();
    upload_texels(elevation_.name(), upload);
    const std::vector<std::int16_t> normals =
        clipmap::normal_texture_rows(upload.normals, upload.rect.width, upload.rect.height);
    glTextureSubImage3D(normals_.name(), 0, 2 * upload.rect.x, 2 * upload.rect.y, upload.level,
                        2 * upload.rect.width, 2 * upload.rect.height, 1, GL_RG, GL_SHORT,
                        normals.data());
    if (!upload.classes.empty()) {
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of bytes
      glTextureSubImage3D(classes_.name(), 0, upload.rect.x, upload.rect.y, upload.level,
                          upload.rect.width, upload.rect.height, 1, GL_RED_INTEGER,
                          GL_UNSIGNED_BYTE, upload.classes.data());
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
  }
  stats_.texels_uploaded = texels;
}

void ClipmapLandPass::draw(const SensorView& view, const Lighting& lighting) {
  use_view_program(program_.name(), view, lighting);
  glBindTextureUnit(0, elevation_.name());
  glBindTextureUnit(4, normals_.name());
  if (classes_) glBindTextureUnit(1, classes_.name());
  if (splat_) splat_->bind(program_.name(), view.pose.position_enu);
  const glm::dmat4 view_projection =
      geo::camera_relative_view_projection(view.intrinsics, view.pose, view.near_m);
  const clipmap::LevelSet& set = *levels_;
  // No culling function when culling is off: the regions are drawn whole.
  ClipmapGeometry::Culled culled;
  if (set.options().culling)
    culled = [&](const clipmap::LevelLayout& level, const clipmap::Region& region) {
      return set.culled(clipmap::LevelSet::Layer::kLand, view_projection, view.pose.position_enu,
                        level.level + set.land_offset(), level, region);
    };
  stats_.draw = geometry_->draw(program_.name(), set.land_layout(), set.land_store(),
                                set.last_update().centre_map, stats_.first_level, view, culled);
}

}  // namespace littoral::render
