#include "scene/units.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace periship::scene {
namespace {

std::string unit_error(std::string_view text, Dimension dim) {
  try {
    parse_quantity(text, dim);
  } catch (const UnitError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Case {
  const char* text;
  Dimension dim;
  double si;
};

TEST(Units, EveryUnitConvertsToSi) {
  using D = Dimension;
  const std::vector<Case> cases{
      {"5 %", D::Dimensionless, 0.05},
      {"2 m", D::Length, 2.0},
      {"70 mm", D::Length, 0.07},
      {"3 cm", D::Length, 0.03},
      {"1.5 km", D::Length, 1500.0},
      {"30 m^2", D::Area, 30.0},
      {"30 m2", D::Area, 30.0},
      {"5 mm^2", D::Area, 5e-6},
      {"4 cm^2", D::Area, 4e-4},
      {"2 m^3", D::Volume, 2.0},
      {"8 mm^3", D::Volume, 8e-9},
      {"6 cm^3", D::Volume, 6e-6},
      {"3 L", D::Volume, 3e-3},
      {"1 s", D::Time, 1.0},
      {"5 ms", D::Time, 5e-3},
      {"20 us", D::Time, 2e-5},
      {"2 min", D::Time, 120.0},
      {"1.5 h", D::Time, 5400.0},
      {"3 m/s", D::Velocity, 3.0},
      {"40 mm/s", D::Velocity, 0.04},
      {"36 km/h", D::Velocity, 10.0},
      {"9.81 m/s^2", D::Acceleration, 9.81},
      {"12 N", D::Force, 12.0},
      {"3 kN", D::Force, 3000.0},
      {"2 MN", D::Force, 2e6},
      {"100 Pa", D::Pressure, 100.0},
      {"5 kPa", D::Pressure, 5000.0},
      {"0.5 MPa", D::Pressure, 5e5},
      {"1.8 GPa", D::Pressure, 1.8e9},
      {"917 kg/m^3", D::Density, 917.0},
      {"0.917 g/cm^3", D::Density, 917.0},
      {"1e4 N/m^3", D::ForceDensity, 1e4},
      {"200 N/m", D::Stiffness, 200.0},
      {"3 kN/m", D::Stiffness, 3000.0},
      {"80 kg", D::Mass, 80.0},
      {"2.5 t", D::Mass, 2500.0},
  };
  // measured 0 ulps for all 36; DOUBLE_EQ's 4 ulps allow a compound unit's factor rounded in another order
  for (const Case& c : cases) EXPECT_DOUBLE_EQ(parse_quantity(c.text, c.dim), c.si) << c.text;
}

TEST(Units, DecimalSubUnitsAndKnotAreExact) {
  // Division by the sub-unit ratio gives the correctly rounded value, not 70 * 0.001.
  EXPECT_EQ(parse_quantity("70 mm", Dimension::Length), 0.07);
  EXPECT_EQ(parse_quantity("30 m^2", Dimension::Area), 30.0);
  EXPECT_EQ(parse_quantity("1.8 GPa", Dimension::Pressure), 1.8e9);
  EXPECT_EQ(parse_quantity("7 kn", Dimension::Velocity), 7.0 * 1852.0 / 3600.0);
}

TEST(Units, NumberGrammarAccepts) {
  EXPECT_EQ(parse_quantity("1e-3", Dimension::Length), 1e-3);
  EXPECT_EQ(parse_quantity("-2.5", Dimension::Force), -2.5);
  EXPECT_EQ(parse_quantity("+3", Dimension::Time), 3.0);
  EXPECT_EQ(parse_quantity("  4  ", Dimension::Mass), 4.0);
  EXPECT_EQ(parse_quantity(".5", Dimension::Dimensionless), 0.5);
  EXPECT_EQ(parse_quantity("70mm", Dimension::Length), 0.07);
  EXPECT_EQ(parse_quantity("-3 cm", Dimension::Length), -0.03);
}

TEST(Units, NumberGrammarRejects) {
  for (const char* bad : {"1.2.3", "abc", "", "   ", "nan", "inf", "-inf", "+-3", "1,5", "0x10", "1e999", "mm", "3 4", ".inf"})
    EXPECT_THROW(parse_quantity(bad, Dimension::Length), UnitError) << '"' << bad << '"';
  EXPECT_FALSE(parse_number("5 m").has_value());
  EXPECT_FALSE(parse_number("nan").has_value());
  EXPECT_EQ(parse_number(" -2.5e1 "), -25.0);
}

TEST(Units, NotANumberMessages) {
  EXPECT_EQ(unit_error("1.2.3", Dimension::Length),
            "\"1.2.3\" is not a number; expected a length (accepted units: m, mm, cm, km)");
  EXPECT_EQ(unit_error("", Dimension::Dimensionless), "empty value; expected a number");
  EXPECT_EQ(unit_error("nan", Dimension::Dimensionless), "\"nan\" is not a number");
}

TEST(Units, WrongDimensionMessage) {
  EXPECT_EQ(unit_error("7 kg", Dimension::Velocity),
            "\"7 kg\" has unit \"kg\", which is a mass; expected a velocity "
            "(accepted units: m/s, mm/s, cm/s, km/h, kn)");
  EXPECT_EQ(unit_error("2 m^2", Dimension::Acceleration),
            "\"2 m^2\" has unit \"m^2\", which is an area; expected an acceleration "
            "(accepted units: m/s^2)");
  EXPECT_EQ(unit_error("0.5 m", Dimension::Dimensionless),
            "\"0.5 m\" has unit \"m\", which is a length; expected a dimensionless number "
            "(accepted units: none or %)");
}

TEST(Units, UnknownUnitMessage) {
  EXPECT_EQ(unit_error("3 mps", Dimension::Velocity), "unknown unit \"mps\"; accepted for a velocity: m/s, mm/s, cm/s, km/h, kn");
  // Capitalisation slips get a suggestion.
  EXPECT_EQ(unit_error("2 Mpa", Dimension::Pressure),
            "unknown unit \"Mpa\"; accepted for a pressure: Pa, kPa, MPa, GPa "
            "(did you mean \"MPa\"?)");
}

TEST(Units, NamesAndAcceptedLists) {
  EXPECT_EQ(dimension_name(Dimension::ForceDensity), "force density");
  EXPECT_EQ(dimension_name(Dimension::Stiffness), "stiffness");
  EXPECT_EQ(accepted_units(Dimension::Volume), "m^3, mm^3, cm^3, L");
  EXPECT_EQ(accepted_units(Dimension::Time), "s, ms, us, min, h");
  EXPECT_EQ(accepted_units(Dimension::Density), "kg/m^3, g/cm^3");
  EXPECT_EQ(accepted_units(Dimension::Mass), "kg, t");
  EXPECT_EQ(si_unit(Dimension::ForceDensity), "N/m^3");
  EXPECT_EQ(si_unit(Dimension::Dimensionless), "");
}

TEST(Units, FormatRoundTrips) {
  EXPECT_EQ(format_quantity(0.07, Dimension::Length), "0.07 m");
  EXPECT_EQ(format_quantity(1.8e9, Dimension::Pressure), "1.8e+09 Pa");
  EXPECT_EQ(format_quantity(0.5, Dimension::Dimensionless), "0.5");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, -7.0 * 1852.0 / 3600.0, 6.02e23})
    EXPECT_EQ(parse_quantity(format_quantity(v, Dimension::Velocity), Dimension::Velocity), v);
}

}  // namespace
}  // namespace periship::scene
