#pragma once
// Physical quantities in case files: "70 mm", "1.8 GPa", "7 kn". Everything inside the
// simulator is SI; units exist only at the input boundary, so they are converted here once.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace periship::scene {

// ForceDensity: N/m^3 (body force per unit volume); Stiffness: N/m.
enum class Dimension {
  Dimensionless,
  Length,
  Area,
  Volume,
  Time,
  Velocity,
  Acceleration,
  Force,
  Pressure,
  Density,
  ForceDensity,
  Stiffness,
  Mass
};

// A value that is not a number, or has a unit that is unknown or of the wrong dimension.
// The message is complete in itself; the case reader adds file, line and key.
class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses a number optionally followed by a unit ("70 mm", "70mm", "-2.5", "+3", "5 %") and
// returns the SI value. A bare number is taken as SI already. The number must be finite and
// parse completely: "1.2.3", "nan", "inf", "0x10" and "" are rejected. Units are case
// sensitive (mPa and MPa differ by 10^9). Throws UnitError.
double parse_quantity(std::string_view text, Dimension expected);

// Strict parse of a bare finite number (same number grammar as parse_quantity, no unit).
std::optional<double> parse_number(std::string_view text);

// "length", "force density", "dimensionless number": used in messages.
std::string_view dimension_name(Dimension dim);

// SI unit symbol that values of this dimension are stored in ("m/s"; "" for dimensionless).
std::string_view si_unit(Dimension dim);

// Units accepted for a dimension, for messages: "m/s, mm/s, km/h, kn".
std::string accepted_units(Dimension dim);

// Shortest text that parses back to exactly si: "0.07 m", "1.8e+09 Pa", "0.5".
std::string format_quantity(double si, Dimension dim);

// "a length (accepted units: m, mm, cm, km)", or "a number" when there is no unit to give.
std::string expected_quantity(Dimension dim);

// The text helpers of case files: white space (" \t\r\n") trimmed from both ends; ASCII lower case.
std::string_view trim(std::string_view s);
std::string lower(std::string_view s);

}  // namespace periship::scene
