// `littoral bench water SCENE [--repeats R] [--out DIR]`: the coastal frame against the floor of
// the rasteriser it runs on. The scene's first sensor renders every frame of the scenario as
// `littoral render` does (nothing written): the first frame's update (every level filled, the
// ocean evaluated and uploaded) and the medians of frames 1 ... (draw, update, ocean); then, at
// the last frame's view, the same frame R times more (a static camera), and its floor: the land
// and water triangles it drew there (the regions its culling kept; still water, no waves) as one
// static mesh through the reference renderer, range only and with the visual image, R times
// each; and every region of its levels so (culling off). One row a run, appended to DIR/water_floor.csv.

#include "app/bench_support.hpp"
#include "app/commands.hpp"
#include "app/gl_platform.hpp"
#include "app/session.hpp"
#include "clipmap/culling.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "render/reference_renderer.hpp"
#include "scene/scene_reader.hpp"

#include <cstdio>
#include <fstream>

namespace littoral::app {
namespace {

// The static mesh of the levels the frame lays out at its viewer, the land's then the water's:
// with `culled`, only the regions and pieces the frame drew (the level set's culling for `view`).
terrain::TerrainMesh floor_mesh(const world::World& world, const clipmap::LevelSet& set,
                                const render::SensorView& view, bool culled) {
  const glm::dmat4 view_projection = geo::camera_relative_view_projection(view.intrinsics, view.pose, view.near_m);
  const auto drawn = [&](clipmap::LevelSet::Layer layer, int offset, std::vector<clipmap::LevelLayout> levels) {
    if (!culled) return levels;
    // As the frame culls them: whole regions, then the pieces of the blocks it meets.
    const auto culled_here = [&](const clipmap::LevelLayout& level, const clipmap::Region& region) {
      return set.culled(layer, view_projection, view.pose.position_enu, level.level + offset, level, region);
    };
    for (clipmap::LevelLayout& level : levels) {
      std::vector<clipmap::Region> kept;
      const auto culled_in_level = [&](const clipmap::Region& region) {
        return culled_here(level, region);
      };
      for (const clipmap::Region& whole : level.regions) {
        const clipmap::DrawnPieces parts = clipmap::drawn_pieces(whole, culled_in_level);
        kept.insert(kept.end(), parts.drawn.begin(), parts.drawn.end());
      }
      level.regions = std::move(kept);
    }
    return levels;
  };
  const clipmap::LevelSetUpdate& update = set.last_update();
  const glm::dvec2 viewer = update.centre_map;
  terrain::TerrainMesh mesh;
  auto append = [&](const terrain::TerrainMesh& part) {
    const auto first = static_cast<std::uint32_t>(mesh.positions_enu.size());
    mesh.positions_enu.insert(mesh.positions_enu.end(), part.positions_enu.begin(), part.positions_enu.end());
    mesh.normals_enu.insert(mesh.normals_enu.end(), part.normals_enu.begin(), part.normals_enu.end());
    mesh.heights_m.insert(mesh.heights_m.end(), part.heights_m.begin(), part.heights_m.end());
    mesh.slopes_deg.insert(mesh.slopes_deg.end(), part.slopes_deg.begin(), part.slopes_deg.end());
    for (const std::uint32_t index : part.indices) mesh.indices.push_back(first + index);
  };
  if (set.has_land()) {
    clipmap::LevelStore land(*world.package(), world.frame(), set.land_layout(), clipmap::StoreLayer::kTerrain);
    const auto levels = drawn(clipmap::LevelSet::Layer::kLand, set.land_offset(),
                              set.land_layout().levels_around(land.viewer_cells(viewer.x),
                                                              land.viewer_cells(viewer.y), update.land_first));
    append(clipmap_mesh(levels, set.land_layout().n(), land));
  }
  if (set.has_water()) {
    const clipmap::LevelStore& drawn_store = set.water_store();
    clipmap::LevelStore water(*world.package(), world.frame(), set.layout(), clipmap::StoreLayer::kWater,
                              drawn_store.level_offset());
    water.set_sea_beyond_data(drawn_store.sea_beyond_data());
    const auto levels = drawn(clipmap::LevelSet::Layer::kWater, 0,
                              set.layout().levels_around(water.viewer_cells(viewer.x), water.viewer_cells(viewer.y),
                                                         update.water_first));
    append(clipmap_mesh(levels, set.layout().n(), water));
  }
  return mesh;
}

double median_of(const std::vector<render::SensorFrame>& frames, double (*field)(const render::SensorFrame&)) {
  std::vector<double> values;
  for (const render::SensorFrame& f : frames) values.push_back(field(f));
  return median(values);
}

}  // namespace

void bench_water_command(const WaterBenchOptions& options, std::ostream& out) {
  Session session(read_scene(options.scene), [] { return make_context(Platform::kAuto); }, true);
  render::FrameRenderer& renderer = session.renderer();
  const SensorConfig& sensor = session.scene().sensors.front();
  if (renderer.levels() == nullptr || !renderer.levels()->has_water()) {
    throw InputError(options.scene.string() + ": the scene draws no sea on a level set (bench water measures the water pass)");
  }
  const int frames = session.scene().frames.count;
  render::SensorFrame first = renderer.render(sensor, 0);
  std::vector<render::SensorFrame> flight;
  for (int k = 1; k < frames; ++k) flight.push_back(renderer.render(sensor, k));
  std::vector<double> static_ms;
  render::SensorFrame last;
  for (int r = 0; r < options.repeats; ++r) {
    last = renderer.render(sensor, frames - 1);
    static_ms.push_back(last.clipmap.draw_ms);
  }
  const render::SensorView view{geo::intrinsics_of(last.posed), last.pose, last.posed.near_m, last.posed.max_range_m};
  const clipmap::LevelSet* set = renderer.last_levels();  // the viewer's, or its footprint's
  const terrain::TerrainMesh mesh = floor_mesh(session.world(), *set, view, true);
  const terrain::TerrainMesh unculled = floor_mesh(session.world(), *set, view, false);
  const auto floor_ms = [&](const terrain::TerrainMesh& m, bool visual) {
    render::ReferenceRenderer bare(m, visual);
    std::vector<double> ms;
    for (int r = 0; r <= options.repeats; ++r) {
      bare.render(view, render::Lighting{});
      if (r > 0) ms.push_back(bare.last_timings().draw_ms);
    }
    return median(ms);
  };
  const double floor_range = floor_ms(mesh, false), floor_visual = floor_ms(mesh, true);
  const double unculled_visual = floor_ms(unculled, true);
  std::filesystem::create_directories(options.out);
  const std::filesystem::path csv = options.out / "water_floor.csv";
  const bool header = !std::filesystem::exists(csv);
  std::ofstream file(csv, std::ios::app);
  if (!file) throw RuntimeFailure("cannot write " + csv.string());
  if (header) {
    file << "scene,sensor,width,height,frames,first_update_ms,first_level_data_ms,first_ocean_ms,"
            "first_fields_ms,update_median_ms,level_data_median_ms,ocean_median_ms,fields_median_ms,"
            "draw_median_ms,static_draw_median_ms,triangles,water_triangles,floor_triangles,"
            "floor_range_ms,floor_visual_ms,static_over_floor_visual,unculled_floor_triangles,"
            "unculled_floor_visual_ms\n";
  }
  char line[768];
  std::snprintf(
      line, sizeof line, "%s,%s,%d,%d,%d,%.1f,%.1f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.1f,%.1f,%zu,%zu,%zu,%.1f,%.1f,%.3f,%zu,%.1f\n",
      session.scene().name.c_str(), sensor.name.c_str(), sensor.width_px, sensor.height_px, frames,
      first.clipmap.update_ms, first.clipmap.level_data_ms, first.ocean_ms, first.clipmap.water.fields_ms,
      median_of(flight, [](const render::SensorFrame& f) { return f.clipmap.update_ms; }),
      median_of(flight, [](const render::SensorFrame& f) { return f.clipmap.level_data_ms; }),
      median_of(flight, [](const render::SensorFrame& f) { return f.ocean_ms; }),
      median_of(flight, [](const render::SensorFrame& f) { return f.clipmap.water.fields_ms; }),
      median_of(flight, [](const render::SensorFrame& f) { return f.clipmap.draw_ms; }), median(static_ms),
      last.clipmap.triangles, last.clipmap.water.draw.triangles, mesh.triangle_count(), floor_range, floor_visual,
      median(static_ms) / floor_visual, unculled.triangle_count(), unculled_visual);
  file << line;
  out << csv.string() << '\n' << line;
}

}  // namespace littoral::app
