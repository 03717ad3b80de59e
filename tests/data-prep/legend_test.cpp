// Legends: every built-in one parses onto the material classes; bad CSV names file and line.

#include "core/error.hpp"
#include "data-prep/legend.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace littoral::prep {
namespace {

using ::testing::HasSubstr;

TEST(LegendTest, EveryBuiltInLegendLoads) {
  const auto names = builtin_legend_names();
  EXPECT_EQ(names.size(), 7u);
  for (const auto name : names) {
    const Legend legend = load_legend(std::string(name));
    EXPECT_GE(legend.entries.size(), 11u) << name;
    bool any_water = false;
    for (const auto& [code, entry] : legend.entries) {
      if (entry.material == lcc::kNoMaterial) continue;
      any_water = any_water || lcc::material_info(lcc::Material{entry.material}).water;
    }
    EXPECT_TRUE(any_water) << name << " has a water class";
  }
}

TEST(LegendTest, CorineHasAllFortyFourLevelThreeCodes) {
  const Legend corine = load_legend("corine");
  int level_three = 0;
  for (const auto& [code, entry] : corine.entries) level_three += code >= 111 && code <= 523;
  EXPECT_EQ(level_three, 44);
  EXPECT_EQ(corine.entries.at(512).material, std::uint8_t(lcc::Material::kInlandWater));
  EXPECT_EQ(corine.entries.at(523).material, std::uint8_t(lcc::Material::kSeaWater));
}

TEST(LegendTest, QuotedNamesWithCommasParse) {
  const Legend legend = parse_legend(
      "# test\ncode,name,material\n331,\"Beaches, dunes, sands\",sand\n", "test.csv");
  EXPECT_EQ(legend.entries.at(331).name, "Beaches, dunes, sands");
}

TEST(LegendTest, BadRowsNameTheFileAndLine) {
  auto message = [](const char* text) {
    try {
      parse_legend(text, "mine.csv");
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("code,name,material\n1,a,forest\n"),
              HasSubstr("mine.csv: line 2: material 'forest' is not one of"));
  EXPECT_THAT(message("code,name,material\n1,a,sand\n1,b,sand\n"),
              HasSubstr("line 3: code 1 is listed twice"));
  EXPECT_THAT(message("code,name,material\nx,a,sand\n"), HasSubstr("code 'x' is not an integer"));
  EXPECT_THAT(message("value,label\n"), HasSubstr("line 1: expected the header"));
  EXPECT_THAT(message("code,name,material\n1,a\n"), HasSubstr("expected 3 fields"));
}

TEST(LegendTest, UnknownNameSuggestsTheClosestBuiltIn) {
  try {
    load_legend("corrine");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'corine'?"));
  }
}

}  // namespace
}  // namespace littoral::prep
