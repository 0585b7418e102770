#include "gpgstack/names/name_table.hpp"

#include <gtest/gtest.h>

namespace {

enum class Colour { Red, Green, Blue };

constexpr gpgstack::names::NameTable kColourNames{
    std::pair{Colour::Red, std::string_view("red")},
    std::pair{Colour::Green, std::string_view("green")},
    std::pair{Colour::Blue, std::string_view("blue")}};

TEST(NameTable, EveryValueRoundTrips) {
  for (const auto& [value, name] : kColourNames.entries) {
    EXPECT_EQ(kColourNames.name(value), name);
    EXPECT_EQ(kColourNames.parse(name), value);
  }
}

TEST(NameTable, UnknownNamesAndValuesAreReported) {
  EXPECT_FALSE(kColourNames.parse("Red").has_value());
  EXPECT_FALSE(kColourNames.parse("").has_value());
  EXPECT_EQ(kColourNames.name(static_cast<Colour>(7)), "invalid");
}

TEST(NameTable, AlternativesListEveryName) {
  EXPECT_EQ(kColourNames.alternatives(), "red, green or blue");
}

TEST(NameTable, UsableAtCompileTime) {
  static_assert(kColourNames.parse("green") == Colour::Green);
  static_assert(kColourNames.name(Colour::Blue) == "blue");
}

}  // namespace
