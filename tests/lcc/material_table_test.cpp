// The material table: the built-in one covers every class with admissible values, every
// built-in legend lands on classes it has, band attributes are the Planck radiance of the
// temperature model, and malformed tables name file, line and column.

#include "core/error.hpp"
#include "data-prep/legend.hpp"
#include "lcc/material_table.hpp"
#include "radiometry/planck.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace littoral::lcc {
namespace {

using ::testing::HasSubstr;

TEST(MaterialTableTest, BuiltInTableHasEveryClass) {
  const MaterialTable table = MaterialTable::builtin();
  ASSERT_EQ(table.all().size(), lcc::materials().size());
  for (const lcc::MaterialInfo& info : lcc::materials()) {
    const MaterialProperties& m = table[info.material];
    EXPECT_EQ(m.material, info.material) << info.name;
    EXPECT_GT(m.emissivity_lwir, 0.8) << info.name;  // natural surfaces: 0.82 (sand) .. 0.99
  }
  // Snow: bright at 1.064 um, dark at 1.55 um; water dark in both.
  EXPECT_GT(table[lcc::Material::kSnowIce].reflectance_1064, 0.5);
  EXPECT_LT(table[lcc::Material::kSnowIce].reflectance_1550, 0.2);
  EXPECT_LT(table[lcc::Material::kSeaWater].reflectance_1064, 0.05);
}

TEST(MaterialTableTest, EveryBuiltInLegendMapsOntoTheTable) {
  const MaterialTable table = MaterialTable::builtin();
  for (const std::string_view name : prep::builtin_legend_names()) {
    const prep::Legend legend = prep::load_legend(std::string(name));
    for (const auto& [code, entry] : legend.entries) {
      if (entry.material == lcc::kNoMaterial) continue;  // codes with no class (no data)
      const auto material = static_cast<lcc::Material>(entry.material);
      EXPECT_EQ(table[material].material, material) << name << " code " << code;
    }
  }
}

TEST(MaterialTableTest, BandAttributesArePlanckOfTheTemperatureModel) {
  const MaterialTable table = MaterialTable::builtin();
  const double sun = 35.0;
  const BandAttributes lwir = band_attributes(table, radiometry::lwir_band(), sun);
  const MaterialProperties& rock = table[lcc::Material::kBareRock];
  const double t = rock.temperature_k + rock.sun_heating_k * std::sin(35.0 * std::numbers::pi / 180.0);
  const std::size_t i = static_cast<std::size_t>(lcc::Material::kBareRock) - 1;
  EXPECT_NEAR(lwir.emitted_radiance[i],
              rock.emissivity_lwir * radiometry::band_radiance(8e-6, 12e-6, t), 1e-12);
  EXPECT_NEAR(lwir.reflectance[i], 1.0 - rock.emissivity_lwir, 1e-15);
  // Night: the base temperature alone.
  EXPECT_NEAR(rock.temperature(-10.0), rock.temperature_k, 1e-12);
  const BandAttributes laser = band_attributes(table, radiometry::laser_band(1.3e-6), sun);
  EXPECT_NEAR(laser.reflectance[i],
              rock.reflectance_1064 + (1.3 - 1.064) / (1.55 - 1.064) * (rock.reflectance_1550 - rock.reflectance_1064),
              1e-9);
}

TEST(MaterialTableTest, MalformedTablesAreRefusedWithFileLineAndColumn) {
  const std::string header =
      "name,albedo_r,albedo_g,albedo_b,roughness,temperature_k,sun_heating_k,emissivity_mwir,"
      "emissivity_lwir,reflectance_1064,reflectance_1550,specular,shininess\n";
  const std::string good = "sand,0.4,0.36,0.28,0.8,289,20,0.82,0.9,0.45,0.5,0.02,5\n";
  struct Case {
    std::string text;
    std::vector<const char*> parts;
  };
  const Case cases[] = {
      {header + "sandd,0.4,0.36,0.28,0.8,289,20,0.82,0.9,0.45,0.5,0.02,5\n", {"line 2", "'sandd' is not a material class"}},
      {header + good + good, {"line 3", "appears twice"}},
      {header + "sand,0.4,0.36,0.28,0.8,289,20,0.82,1.2,0.45,0.5,0.02,5\n", {"line 2", "emissivity_lwir", "'1.2'"}},
      {header + "sand,0.4,0.36,0.28,0.8,20,20,0.82,0.9,0.45,0.5,0.02,5\n", {"temperature_k", "(150"}},
      {header + "sand,0.4,x,0.28,0.8,289,20,0.82,0.9,0.45,0.5,0.02,5\n", {"albedo_g", "'x'"}},
      {header + good, {"no row for material 'sea_water'"}},
      {"name,albedo_r\nsand,0.4\n", {"line 1", "no column"}},
  };
  for (const Case& c : cases) {
    try {
      MaterialTable::parse(c.text, "test.csv");
      ADD_FAILURE() << c.text;
    } catch (const DataError& error) {
      EXPECT_THAT(error.what(), HasSubstr("test.csv"));
      for (const char* part : c.parts) EXPECT_THAT(error.what(), HasSubstr(part)) << c.text;
    }
  }
  EXPECT_THROW(MaterialTable::read_csv("/no/such/materials.csv"), DataError);
}

}  // namespace
}  // namespace littoral::lcc
