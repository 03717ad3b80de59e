#pragma once
// The land on the level set (Losasso & Hoppe 2004; Asirvatham & Hoppe 2005): the land layer's
// levels of clipmap/level_set.hpp drawn with one attribute-less draw per region, the vertex
// shader fetching each vertex from its level's wrapped texture (shaders/clipmap_terrain.vert)
// and the fragment shader its normal from the level's normal map (clipmap/normal_map.hpp) and,
// with a class layer, its material class — splatted across class boundaries when the plan says
// so (land_cover_splat.hpp). prepare() uploads the texels the level set's update brought (the
// exposed toroidal strips); draw() draws from the finest current land level. Needs a current
// OpenGL 4.5 context.

#include "clipmap/level_set.hpp"
#include "gl/objects.hpp"
#include "render/clipmap_draw.hpp"
#include "render/pass.hpp"

#include <memory>

namespace littoral::render {

class LandCoverSplat;
struct SplatOptions;

// What the land pass did in its last frame.
struct LandStats {
  std::uint64_t texels_uploaded = 0;
  std::size_t upload_bytes = 0;
  ClipmapDrawStats draw;
  int first_level = 0;  // the finest land level drawn (height rule, then streaming)
};

class ClipmapLandPass final : public Pass {
 public:
  // `levels` (with a land layer) and `geometry` must outlive the pass.
  ClipmapLandPass(clipmap::LevelSet& levels, ClipmapGeometry& geometry, bool with_visual);
  ~ClipmapLandPass() override;

  // Blends the land cover's tileable regions across class boundaries from now on; without it,
  // class edges are hard and each class is its mean. Without a class layer: no change.
  void enable_splatting(const SplatOptions& options);
  bool splatting() const { return splat_ != nullptr; }
  const LandCoverSplat* splat() const { return splat_.get(); }

  PassKind kind() const override { return PassKind::kLand; }
  void prepare(const SensorView& view) override;
  void draw(const SensorView& view, const Lighting& lighting) override;
  std::size_t triangles() const override { return stats_.draw.triangles; }
  // The level textures (fixed by n and the level count) and the splat's regions.
  std::size_t gpu_bytes() const override;
  std::size_t level_texture_bytes() const;  // one level's: elevation, normals, classes

  const LandStats& last_stats() const { return stats_; }
  // The class layer's texture array (R8UI, one layer per level; 0 without a class layer).
  GLuint class_texture() const { return classes_ ? classes_.name() : 0; }

 private:
  static constexpr int kClassSlots = 32;  // shaders/reference_terrain.frag class_albedo[]
  void build_program();
  void set_class_albedos();

  clipmap::LevelSet* levels_;
  ClipmapGeometry* geometry_;
  bool with_visual_;
  gl::Texture elevation_;
  gl::Texture normals_;
  gl::Texture classes_;
  gl::Program program_;
  std::unique_ptr<LandCoverSplat> splat_;
  LandStats stats_;
};

}  // namespace littoral::render
