#include "engine/util/enum_names.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ruda {
namespace {

enum class Colour { kRed, kGreen, kBlue };
const EnumNames<Colour, 3> kColours = {
    {{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}}};

TEST(EnumNamesTest, ANameAndItsValueAreReadFromOneTable) {
  for (const auto& [value, name] : kColours) {
    EXPECT_STREQ(enum_name(kColours, value), name);
    EXPECT_EQ(parse_enum(kColours, name, "colour"), value);
  }
  EXPECT_STREQ(enum_name(kColours, static_cast<Colour>(7)), "unknown");
}

TEST(EnumNamesTest, AnUnknownNameIsRefusedListingTheKnownOnes) {
  try {
    parse_enum(kColours, "mauve", "colour");
    FAIL() << "mauve was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown colour 'mauve' (red, green or blue)");
  }
}

}  // namespace
}  // namespace ruda
