// Boats' parts and their materials: the parametric hulls' "hull" and "deck",
// an OBJ's usemtl parts with their .mtl colours (and a usemtl without one refused), each part's
// row in the fleet's material table (the base class's, the scene's values replacing it), errors
// naming the part and the hull's parts, and the hot spots' temperature field against its
// closed form.

#include "vessel/appearance.hpp"
#include "vessel/hull.hpp"
#include "vessel/obj_hull.hpp"

#include "core/error.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace littoral::vessel {
namespace {

using ::testing::HasSubstr;

std::size_t count_part(const HullMesh& hull, std::size_t part) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < hull.triangles.size(); ++t) n += hull.part_of(t) == part;
  return n;
}

TEST(AppearanceTest, ParametricHullsHaveAHullAndADeck) {
  const HullMesh box = box_hull(10.0, 4.0, 3.0);
  ASSERT_EQ(box.parts.size(), 2u);
  EXPECT_EQ(box.parts[0].name, "hull");
  EXPECT_EQ(box.parts[1].name, "deck");
  EXPECT_EQ(count_part(box, 1), 2u);  // the top quad
  EXPECT_EQ(count_part(box, 0), 10u);
  const HullMesh wigley = wigley_hull(24.0, 5.0, 1.2, 2.0, 40, 12);
  EXPECT_EQ(count_part(wigley, 1), 2u * 40u - 2u);  // a fan a station pair, less the two ends' slivers
  for (std::size_t t = 0; t < wigley.triangles.size(); ++t) {
    if (wigley.part_of(t) != 1) continue;
    for (const std::uint32_t v : wigley.triangles[t]) EXPECT_DOUBLE_EQ(wigley.vertices[v].z, 2.0);
  }
  const HullMesh planing = planing_hull(8.0, 2.5, 0.4, 0.8);
  EXPECT_EQ(count_part(planing, 1), 2u * 24u);
}

// The 4 x 2 x 1 m box of hull_test.cpp with its deck and its stern under their own materials.
constexpr const char* kPartsObj =
    "mtllib parts.mtl\nv -2 -1 0\nv 2 -1 0\nv 2 1 0\nv -2 1 0\nv -2 -1 1\nv 2 -1 1\nv 2 1 1\nv -2 1 1\n"
    "f 1 4 3 2\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nusemtl teak\nf 5 6 7 8\nusemtl engine_hatch\nf 4 1 5 8\n";
constexpr const char* kPartsMtl =
    "newmtl teak\nKd 0.5 0.3 0.1\nKs 0.2 0.2 0.2\nNs 40\nnewmtl engine_hatch\nKd 0.1 0.1 0.1\n";

TEST(AppearanceTest, ObjPartsComeFromUsemtlWithTheirMtlColours) {
  const auto obj = test::write_text_file("obj_parts", "parts.obj", kPartsObj);
  std::ofstream(obj.parent_path() / "parts.mtl") << kPartsMtl;
  const HullMesh hull = read_obj_hull(obj);
  ASSERT_EQ(hull.parts.size(), 3u);
  EXPECT_EQ(hull.parts[1].name, "teak");
  EXPECT_EQ(hull.parts[2].name, "engine_hatch");
  EXPECT_EQ(count_part(hull, 0), 8u);
  EXPECT_EQ(count_part(hull, 1), 2u);
  EXPECT_EQ(count_part(hull, 2), 2u);
  ASSERT_TRUE(hull.parts[1].diffuse && hull.parts[1].specular && hull.parts[1].shininess);
  EXPECT_NEAR((*hull.parts[1].diffuse)[0], 0.5, 1e-6);
  EXPECT_NEAR(*hull.parts[1].specular, 0.2, 1e-6);
  EXPECT_NEAR(*hull.parts[1].shininess, 40.0, 1e-6);
  EXPECT_FALSE(hull.parts[0].diffuse);
  // A usemtl the .mtl does not define would lose the part's name: refused, naming the file.
  const auto bad = test::write_text_file("obj_parts_bad", "parts.obj", kPartsObj);
  std::ofstream(bad.parent_path() / "parts.mtl") << "newmtl teak\nKd 0.5 0.3 0.1\n";
  try {
    read_obj_hull(bad);
    FAIL() << "a usemtl without its material was accepted";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("parts.obj"));
    EXPECT_THAT(e.what(), HasSubstr("usemtl"));
    EXPECT_THAT(e.what(), HasSubstr("engine_hatch"));
  }
}

BoatConfig boat_with_deck() {
  BoatConfig boat;
  boat.name = "patrol";
  BoatPartConfig deck;
  deck.part = "deck";
  deck.base = "sand";
  deck.temperature_k = 310.0;
  deck.emissivity_lwir = 0.8;
  deck.albedo = std::array<double, 3>{0.7, 0.1, 0.1};
  deck.line = 12;
  boat.parts = {deck};
  boat.hot_spots = {HotSpotConfig{-10.0, 0.0, 2.0, 1.5, 420.0}};
  return boat;
}

TEST(AppearanceTest, EachPartGetsItsOwnRowInTheTable) {
  const lcc::MaterialTable base = lcc::MaterialTable::builtin();
  const HullMesh hull = wigley_hull(24.0, 5.0, 1.2, 2.0);
  const std::vector<BoatConfig> boats{boat_with_deck(), BoatConfig{}};
  const std::array<const HullMesh*, 2> hulls{&hull, &hull};
  const FleetAppearance fleet = fleet_appearance(boats, hulls, base, "scene.toml");
  ASSERT_EQ(fleet.boats.size(), 2u);
  EXPECT_EQ(fleet.boats[0].part_codes, (std::vector<int>{128, 129}));
  EXPECT_EQ(fleet.boats[1].part_codes, (std::vector<int>{130, 131}));
  EXPECT_EQ(fleet.materials.extra_count(), 4u);
  const lcc::MaterialProperties& hull_row = *fleet.materials.find(128);
  const lcc::MaterialProperties& vessel = base[lcc::Material::kVesselHull];
  EXPECT_EQ(hull_row.temperature_k, vessel.temperature_k);
  EXPECT_EQ(hull_row.reflectance_1064, vessel.reflectance_1064);
  const lcc::MaterialProperties& deck = *fleet.materials.find(129);
  const lcc::MaterialProperties& sand = base[lcc::Material::kSand];
  EXPECT_EQ(deck.temperature_k, 310.0);
  EXPECT_EQ(deck.emissivity_lwir, 0.8);
  EXPECT_EQ(deck.emissivity_mwir, sand.emissivity_mwir);  // not replaced: the base's
  EXPECT_EQ(deck.reflectance_1550, sand.reflectance_1550);
  EXPECT_EQ(deck.albedo[0], 0.7);
  EXPECT_EQ(deck.temperature_contrast_k, 0.0);
  EXPECT_EQ(fleet.materials.find(132), nullptr);
  EXPECT_EQ(fleet.materials.find(int(lcc::Material::kSand))->temperature_k, sand.temperature_k);
  ASSERT_EQ(fleet.boats[0].hot_spots.size(), 1u);
  EXPECT_EQ(fleet.boats[0].hot_spots[0].temperature_k, 420.0);
}

TEST(AppearanceTest, UnknownPartsAndClassesAreNamed) {
  const HullMesh hull = box_hull(10.0, 4.0, 3.0);
  const std::array<const HullMesh*, 1> hulls{&hull};
  BoatConfig boat = boat_with_deck();
  boat.parts[0].part = "wheelhouse";
  try {
    fleet_appearance({boat}, hulls, lcc::MaterialTable::builtin(), "scene.toml");
    FAIL() << "a part the hull lacks was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_THAT(e.what(), HasSubstr("'wheelhouse'"));
    EXPECT_THAT(e.what(), HasSubstr("\"hull\", \"deck\""));
  }
  boat = boat_with_deck();
  boat.parts[0].base = "teak";
  try {
    fleet_appearance({boat}, hulls, lcc::MaterialTable::builtin(), "scene.toml");
    FAIL() << "an unknown base class was accepted";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("boat.part.base"));
    EXPECT_THAT(e.what(), HasSubstr("'teak'"));
  }
  boat = boat_with_deck();
  boat.hot_spots.assign(kMaxHotSpots + 1, HotSpotConfig{});
  EXPECT_THROW(fleet_appearance({boat}, hulls, lcc::MaterialTable::builtin(), "scene.toml"), SceneError);
}

TEST(AppearanceTest, HotSpotsHeatTheSurfaceAsTheirClosedForm) {
  const std::vector<HotSpot> spots{{{-10.0, 0.0, 2.0}, 1.5, 420.0}, {{5.0, 0.0, 2.0}, 0.5, 360.0}};
  EXPECT_DOUBLE_EQ(surface_temperature(300.0, spots, {-10.0, 0.0, 2.0}), 420.0);
  const double d2 = 1.0 * 1.0 + 0.5 * 0.5;
  EXPECT_NEAR(surface_temperature(300.0, spots, {-9.0, 0.5, 2.0}), 300.0 + 120.0 * std::exp(-d2 / 2.25), 1e-12);
  EXPECT_NEAR(surface_temperature(300.0, spots, {0.0, 0.0, 2.0}), 300.0, 1e-9);  // far from both
  EXPECT_NEAR(surface_temperature(300.0, spots, {5.0, 0.0, 2.0}), 360.0, 1e-12);
  // A spot colder than the part does not cool it.
  const std::vector<HotSpot> cold{{{0.0, 0.0, 0.0}, 1.0, 250.0}};
  EXPECT_DOUBLE_EQ(surface_temperature(300.0, cold, {0.0, 0.0, 0.0}), 300.0);
}

}  // namespace
}  // namespace littoral::vessel
