#include "scene/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace periship::scene {
namespace {

// SI value = number * num / den. A ratio rather than one factor so that decimal
// sub-units divide ("70 mm" = 70/1000, exactly 0.07) instead of multiplying by an
// inexact 0.001, and so that the knot is exactly 1852/3600 m/s.
struct Unit {
  std::string_view symbol;
  Dimension dim;
  double num;
  double den;
  std::string_view alias = {};  // another spelling, accepted but not advertised
};

using D = Dimension;
constexpr std::array kUnits{
    Unit{"%", D::Dimensionless, 1, 100},
    Unit{"m", D::Length, 1, 1},
    Unit{"mm", D::Length, 1, 1e3},
    Unit{"cm", D::Length, 1, 1e2},
    Unit{"km", D::Length, 1e3, 1},
    Unit{"m^2", D::Area, 1, 1, "m2"},
    Unit{"mm^2", D::Area, 1, 1e6, "mm2"},
    Unit{"cm^2", D::Area, 1, 1e4, "cm2"},
    Unit{"m^3", D::Volume, 1, 1, "m3"},
    Unit{"mm^3", D::Volume, 1, 1e9, "mm3"},
    Unit{"cm^3", D::Volume, 1, 1e6, "cm3"},
    Unit{"L", D::Volume, 1, 1e3, "l"},
    Unit{"s", D::Time, 1, 1},
    Unit{"ms", D::Time, 1, 1e3},
    Unit{"us", D::Time, 1, 1e6, "\u00b5s"},
    Unit{"min", D::Time, 60, 1},
    Unit{"h", D::Time, 3600, 1},
    Unit{"m/s", D::Velocity, 1, 1},
    Unit{"mm/s", D::Velocity, 1, 1e3},
    Unit{"cm/s", D::Velocity, 1, 1e2},
    Unit{"km/h", D::Velocity, 1000, 3600},
    Unit{"kn", D::Velocity, 1852, 3600},  // international knot: 1852 m per hour
    Unit{"m/s^2", D::Acceleration, 1, 1, "m/s2"},
    Unit{"N", D::Force, 1, 1},
    Unit{"kN", D::Force, 1e3, 1},
    Unit{"MN", D::Force, 1e6, 1},
    Unit{"Pa", D::Pressure, 1, 1, "N/m^2"},
    Unit{"kPa", D::Pressure, 1e3, 1},
    Unit{"MPa", D::Pressure, 1e6, 1},
    Unit{"GPa", D::Pressure, 1e9, 1},
    Unit{"kg/m^3", D::Density, 1, 1, "kg/m3"},
    Unit{"g/cm^3", D::Density, 1000, 1, "g/cm3"},
    Unit{"N/m^3", D::ForceDensity, 1, 1, "N/m3"},
    Unit{"N/m", D::Stiffness, 1, 1},
    Unit{"kN/m", D::Stiffness, 1e3, 1},
    Unit{"kg", D::Mass, 1, 1},
    Unit{"t", D::Mass, 1000, 1},  // metric tonne
};

const Unit* find_unit(std::string_view symbol) {
  for (const Unit& u : kUnits)
    if (u.symbol == symbol || (!u.alias.empty() && u.alias == symbol)) return &u;  // most rows have no alias
  return nullptr;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A unit starts with a letter, '%' or a non-ASCII byte (µ). Anything else after the number
// ("1.2.3", "1,5", "3-") means the number itself is malformed.
bool can_start_unit(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '%' || static_cast<unsigned char>(c) >= 0x80;
}

std::string with_article(std::string_view noun) {
  const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun.front()) != std::string_view::npos;
  return std::string(vowel ? "an " : "a ") + std::string(noun);
}

struct Split {
  double number = 0;
  std::string_view unit;  // empty for a bare number
};

// Splits "70 mm" into 70 and "mm". std::from_chars is used because it is locale independent
// and reports exactly how much it consumed, but it also accepts "nan"/"inf" and rejects a
// leading '+', so the sign and first digit are checked here.
std::optional<Split> split(std::string_view text) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  if (i >= text.size() || !(is_digit(text[i]) || text[i] == '.')) return std::nullopt;

  double value = 0;
  const char* first = text.data() + i;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec != std::errc() || !std::isfinite(value)) return std::nullopt;

  std::string_view rest(ptr, static_cast<std::size_t>(last - ptr));
  std::string_view unit = trim(rest);
  if (!unit.empty() && !can_start_unit(unit.front())) return std::nullopt;
  return Split{negative ? -value : value, unit};
}

std::string not_a_number(std::string_view text, Dimension expected) {
  std::string msg = text.empty() ? std::string("empty value; expected a number")
                                 : "\"" + std::string(text) + "\" is not a number";
  if (expected != Dimension::Dimensionless) msg += "; expected " + expected_quantity(expected);
  return msg;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string expected_quantity(Dimension dim) {
  if (dim == Dimension::Dimensionless) return "a number";
  return with_article(dimension_name(dim)) + " (accepted units: " + accepted_units(dim) + ")";
}

std::optional<double> parse_number(std::string_view text) {
  const auto s = split(trim(text));
  if (!s || !s->unit.empty()) return std::nullopt;
  return s->number;
}

double parse_quantity(std::string_view text, Dimension expected) {
  text = trim(text);
  const auto s = split(text);
  if (!s) throw UnitError(not_a_number(text, expected));
  if (s->unit.empty()) return s->number;

  const Unit* unit = find_unit(s->unit);
  if (unit == nullptr) {
    std::string msg = "unknown unit \"" + std::string(s->unit) + "\"; accepted for " + with_article(dimension_name(expected)) +
                      ": " + accepted_units(expected);
    // The usual slip is capitalisation ("Mpa", "KN"), so offer a case-insensitive match.
    for (const Unit& u : kUnits)
      if (u.dim == expected && lower(u.symbol) == lower(s->unit)) {
        msg += " (did you mean \"" + std::string(u.symbol) + "\"?)";
        break;
      }
    throw UnitError(msg);
  }
  if (unit->dim != expected)
    throw UnitError("\"" + std::string(text) + "\" has unit \"" + std::string(s->unit) + "\", which is " +
                    with_article(dimension_name(unit->dim)) + "; expected " + with_article(dimension_name(expected)) +
                    " (accepted units: " + accepted_units(expected) + ")");
  return s->number * unit->num / unit->den;
}

std::string_view dimension_name(Dimension dim) {
  // In the order of the enum.
  constexpr std::string_view kNames[] = {
      "dimensionless number", "length",    "area", "volume", "time", "velocity", "acceleration", "force", "pressure", "density",
      "force density",        "stiffness", "mass"};
  return kNames[static_cast<int>(dim)];
}

std::string_view si_unit(Dimension dim) {
  // The first unit with ratio 1 is the SI one; the table keeps it that way.
  for (const Unit& u : kUnits)
    if (u.dim == dim && u.num == 1 && u.den == 1) return u.symbol;
  return "";
}

std::string accepted_units(Dimension dim) {
  std::string out = dim == D::Dimensionless ? "none or " : "";
  const std::size_t start = out.size();
  for (const Unit& u : kUnits)
    if (u.dim == dim) out.append(out.size() > start ? ", " : "").append(u.symbol);
  return out;
}

std::string format_quantity(double si_value, Dimension dim) {
  char buf[64];
  // Shortest round-trip form, so a value written out reads back bit-identical.
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, si_value);
  std::string out(buf, ec == std::errc() ? ptr : buf);
  const std::string_view unit = si_unit(dim);
  if (!unit.empty()) out.append(" ").append(unit);
  return out;
}

}  // namespace periship::scene
