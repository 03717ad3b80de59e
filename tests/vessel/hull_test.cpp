// Hull meshes against closed forms: the box's volume, centroid and inertia; Wigley's volume
// (4/9) L B T below the waterline plus (2/3) L B F above, converging with the mesh; closed
// meshes pass the watertight check and an open one is refused naming its edges.

#include "vessel/hull.hpp"
#include "vessel/hull_forces.hpp"
#include "vessel/obj_hull.hpp"
#include "vessel/water_surface.hpp"

#include "core/error.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::vessel {
namespace {

using ::testing::HasSubstr;

TEST(HullTest, BoxMassPropertiesAreExact) {
  const HullMesh box = box_hull(10.0, 4.0, 3.0);
  EXPECT_TRUE(open_edges(box).empty());
  const SolidProperties p = solid_properties(box);
  EXPECT_NEAR(p.volume_m3, 120.0, 1e-9);
  EXPECT_NEAR(p.centroid.z, 1.5, 1e-12);
  EXPECT_NEAR(p.centroid.x, 0.0, 1e-12);
  // Solid cuboid: I_xx = V (B^2 + D^2) / 12 etc. (density 1), no products of inertia.
  EXPECT_NEAR(p.inertia_per_density[0][0], 120.0 * (16.0 + 9.0) / 12.0, 1e-9);
  EXPECT_NEAR(p.inertia_per_density[1][1], 120.0 * (100.0 + 9.0) / 12.0, 1e-9);
  EXPECT_NEAR(p.inertia_per_density[2][2], 120.0 * (100.0 + 16.0) / 12.0, 1e-9);
  EXPECT_NEAR(p.inertia_per_density[0][1], 0.0, 1e-9);
  EXPECT_NEAR(p.inertia_per_density[1][2], 0.0, 1e-9);
}

TEST(HullTest, WigleyVolumeConvergesToTheClosedForm) {
  const double l = 100.0, b = 10.0, t = 6.25, f = 3.0;
  const double expected = 4.0 / 9.0 * l * b * t + 2.0 / 3.0 * l * b * f;
  double previous_error = 1e30;
  for (const int stations : {20, 40, 80}) {
    const HullMesh hull = wigley_hull(l, b, t, f, stations, stations / 2);
    ASSERT_TRUE(open_edges(hull).empty()) << stations;
    const double error = std::abs(solid_properties(hull).volume_m3 / expected - 1.0);
    EXPECT_LT(error, previous_error);
    previous_error = error;
  }
  EXPECT_LT(previous_error, 2e-3);
}

TEST(HullTest, OpenHullIsRefusedNamingItsEdges) {
  HullMesh box = box_hull(2.0, 1.0, 1.0);
  box.triangles.pop_back();  // a hole in the stern
  try {
    check_watertight(box, "boat.obj");
    FAIL() << "an open hull was accepted";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("boat.obj"));
    EXPECT_THAT(e.what(), HasSubstr("not watertight: 3 edge(s)"));
    EXPECT_THAT(e.what(), HasSubstr("->"));
  }
}

// A 4 x 2 x 1 m box as OBJ quads (triangulated on reading), numbered from 1.
constexpr const char* kBoxObj =
    "# box\nv -2 -1 0\nv 2 -1 0\nv 2 1 0\nv -2 1 0\nv -2 -1 1\nv 2 -1 1\nv 2 1 1\nv -2 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\n";

TEST(HullTest, ObjHullIsReadTriangulatedAndChecked) {
  const auto good = test::write_text_file("obj_hull", "box.obj", std::string(kBoxObj) + "f 4 1 5 8\n");
  const HullMesh box = read_obj_hull(good);
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_NEAR(solid_properties(box).volume_m3, 8.0, 1e-12);
  const auto open = test::write_text_file("obj_hull", "open.obj", kBoxObj);  // no stern
  try {
    read_obj_hull(open);
    FAIL() << "an open OBJ hull was accepted";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("open.obj"));
    EXPECT_THAT(e.what(), HasSubstr("not watertight: 4 edge(s)"));
    EXPECT_THAT(e.what(), HasSubstr("v5 -> v1"));  // the stern face 4 1 5 8 is missing
  }
  // Faces that name vertices the file does not have (found by fuzzing: solid_properties read
  // past the vertex array): refused, naming the face and the vertex.
  for (const char* face : {"f 4 1 5\nf 4 5 80\n", "f 4 1 5\nf 4 5 -20\n"}) {
    const auto bad = test::write_text_file("obj_hull_index", "bad_index.obj", std::string(kBoxObj) + face);
    try {
      read_obj_hull(bad);
      FAIL() << "a face with vertex numbers past the file's was accepted: " << face;
    } catch (const DataError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad_index.obj: face "));
      EXPECT_THAT(e.what(), HasSubstr("but the file has 8 vertices"));
    }
  }
  for (const char* name : {"missing.obj", "empty.obj"}) {
    const auto path = std::string(name) == "empty.obj"
                          ? test::write_text_file("obj_hull_empty", name, "# nothing\nv 0 0 0\n")
                          : test::output_dir("obj_hull_missing") / name;
    try {
      read_obj_hull(path);
      FAIL() << name;
    } catch (const DataError& e) {
      EXPECT_THAT(e.what(), HasSubstr(name));
    }
  }
}

}  // namespace
}  // namespace littoral::vessel

namespace littoral::vessel {
namespace {

// The planing hull is closed, faces outwards, and its after 60 % is the prism of its V section:
// below the waterline that is 2 b (b tan(beta)) / 2 + 2 b (T - b tan(beta)) a metre of length.
TEST(PlaningHullTest, ClosedWithThePrismaticVolumeAft) {
  const double length = 10.0, beam = 3.0, draft = 0.6, freeboard = 1.0, deadrise = 15.0;
  const HullMesh hull = planing_hull(length, beam, draft, freeboard, deadrise);
  EXPECT_NO_THROW(check_watertight(hull, "planing"));
  EXPECT_TRUE(open_edges(hull).empty());
  const SolidProperties solid = solid_properties(hull);
  EXPECT_GT(solid.volume_m3, 0.0);
  const double b = 0.5 * beam, rise = b * std::tan(deadrise * std::numbers::pi / 180.0);
  const double section = b * rise + 2.0 * b * (draft - rise);  // below z = 0
  const double prism = section * 0.6 * length;
  const HullForces f = hull_forces(hull, HullPose{}, CalmWater(0.0), WaterProperties{},
                                   DragCoefficients{}, false);
  EXPECT_GT(f.displaced_volume_m3, prism);                        // plus the forward part
  EXPECT_LT(f.displaced_volume_m3, prism + section * 0.4 * length);  // which is narrower
  EXPECT_LT(f.displaced_volume_m3, solid.volume_m3);
}

}  // namespace
}  // namespace littoral::vessel
