#include "common/units.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace filosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Factors to µm, s, pN, Pa, mg/µm³, rad, 1/s, mg, Pa·s. Density: 1 kg/m³ = 10⁶ mg / 10¹⁸ µm³.
// Viscosity: 1 Pa·s = 1 pN·s/µm²; water is about 1 mPa·s (1 cP).
constexpr std::array kUnits = {
    UnitInfo{"nm", Dimension::length, 1e-3},      UnitInfo{"um", Dimension::length, 1.0},
    UnitInfo{"\u00b5m", Dimension::length, 1.0},  UnitInfo{"\u03bcm", Dimension::length, 1.0},
    UnitInfo{"mm", Dimension::length, 1e3},       UnitInfo{"m", Dimension::length, 1e6},
    UnitInfo{"ms", Dimension::time, 1e-3},        UnitInfo{"s", Dimension::time, 1.0},
    UnitInfo{"min", Dimension::time, 60.0},       UnitInfo{"h", Dimension::time, 3600.0},
    UnitInfo{"pN", Dimension::force, 1.0},        UnitInfo{"nN", Dimension::force, 1e3},
    UnitInfo{"uN", Dimension::force, 1e6},        UnitInfo{"\u00b5N", Dimension::force, 1e6},
    UnitInfo{"\u03bcN", Dimension::force, 1e6},   UnitInfo{"N", Dimension::force, 1e12},
    UnitInfo{"Pa", Dimension::pressure, 1.0},     UnitInfo{"kPa", Dimension::pressure, 1e3},
    UnitInfo{"MPa", Dimension::pressure, 1e6},    UnitInfo{"GPa", Dimension::pressure, 1e9},
    UnitInfo{"mN", Dimension::force, 1e9},        UnitInfo{"us", Dimension::time, 1e-6},
    UnitInfo{"\u00b5s", Dimension::time, 1e-6},   UnitInfo{"kg/m^3", Dimension::density, 1e-12},
    UnitInfo{"g/cm^3", Dimension::density, 1e-9}, UnitInfo{"mg/um^3", Dimension::density, 1.0},
    UnitInfo{"deg", Dimension::angle, kDeg},      UnitInfo{"rad", Dimension::angle, 1.0},
    UnitInfo{"1/s", Dimension::rate, 1.0},        UnitInfo{"mg", Dimension::mass, 1.0},
    UnitInfo{"g", Dimension::mass, 1e3},          UnitInfo{"kg", Dimension::mass, 1e6},
    UnitInfo{"Pa*s", Dimension::viscosity, 1.0},  UnitInfo{"mPa*s", Dimension::viscosity, 1e-3},
    UnitInfo{"cP", Dimension::viscosity, 1e-3},
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "dimensionless number";
    case Dimension::length: return "length";
    case Dimension::time: return "time";
    case Dimension::force: return "force";
    case Dimension::pressure: return "pressure";
    case Dimension::density: return "density";
    case Dimension::angle: return "angle";
    case Dimension::rate: return "rate";
    case Dimension::mass: return "mass";
    case Dimension::viscosity: return "viscosity";
  }
  return "?";
}

std::string_view internal_unit(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "";
    case Dimension::length: return "um";
    case Dimension::time: return "s";
    case Dimension::force: return "pN";
    case Dimension::pressure: return "Pa";
    case Dimension::density: return "mg/um^3";
    case Dimension::angle: return "rad";
    case Dimension::rate: return "1/s";
    case Dimension::mass: return "mg";
    case Dimension::viscosity: return "Pa*s";
  }
  return "";
}

std::string_view example_quantity(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "1.5";
    case Dimension::length: return "2 um";
    case Dimension::time: return "0.01 s";
    case Dimension::force: return "150 pN";
    case Dimension::pressure: return "10 kPa";
    case Dimension::density: return "1000 kg/m^3";
    case Dimension::angle: return "20 deg";
    case Dimension::rate: return "0.1 1/s";
    case Dimension::mass: return "1 mg";
    case Dimension::viscosity: return "1 mPa*s";
  }
  return "";
}

std::optional<UnitInfo> find_unit(std::string_view symbol) {
  for (const auto& u : kUnits) {
    if (u.symbol == symbol) return u;
  }
  return std::nullopt;
}

std::string units_of(Dimension d) {
  std::string out;
  for (const auto& u : kUnits) {
    if (u.dimension != d) continue;
    if (!out.empty()) out += ", ";
    out += u.symbol;
  }
  return out;
}

std::optional<double> parse_quantity(std::string_view text, Dimension expected, std::string* why) {
  const std::string_view s = trim(text);
  double number = 0.0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no leading '+'
  const auto [ptr, ec] = std::from_chars(first, last, number);
  if (ec != std::errc() || ptr == first) {
    if (why) *why = "no number at the start";
    return std::nullopt;
  }
  if (!std::isfinite(number)) {
    if (why) *why = "the number is not finite";
    return std::nullopt;
  }
  const std::string_view symbol = trim(std::string_view(ptr, static_cast<std::size_t>(last - ptr)));
  if (symbol.empty()) {
    if (why) *why = "no unit";
    return std::nullopt;
  }
  const auto unit = find_unit(symbol);
  if (!unit) {
    if (why) *why = "unknown unit '" + std::string(symbol) + "'";
    return std::nullopt;
  }
  if (unit->dimension != expected) {
    if (why) {
      *why = "'" + std::string(symbol) + "' is a unit of " +
             std::string(dimension_name(unit->dimension)) + ", not of " +
             std::string(dimension_name(expected));
    }
    return std::nullopt;
  }
  return number * unit->to_internal;
}

std::string format_double(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, ptr);
}

std::string format_rounded(double internal_value, Dimension d, int significant) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", significant, internal_value);
  const std::string number(buffer);
  return d == Dimension::dimensionless ? number : number + " " + std::string(internal_unit(d));
}

std::string format_quantity(double internal_value, Dimension d) {
  if (d == Dimension::dimensionless) return format_double(internal_value);
  return format_double(internal_value) + " " + std::string(internal_unit(d));
}

}  // namespace filosim
