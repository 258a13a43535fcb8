#pragma once
// Physical units of the scene format (docs/scene-format.md, "Quantities carry units").
//
// Every dimensional value is converted once, when a scene is loaded, to the internal system
// µm, s, pN, Pa (= pN/µm²), mg; no other code converts units. 1 pN = 1 mg·µm/s², so the
// system is consistent: F = m a holds without factors.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace filosim {

enum class Dimension {
  dimensionless,
  length,
  time,
  force,
  pressure,
  density,
  angle,
  rate,
  mass,
  viscosity
};

/// "length", "time", ...: for messages.
std::string_view dimension_name(Dimension d);
/// The internal unit of a dimension as written in resolved scenes ("um", "s", "pN", ...).
std::string_view internal_unit(Dimension d);
/// An example value of a dimension for messages ("2 um", "150 pN", ...).
std::string_view example_quantity(Dimension d);

/// A unit symbol understood in scenes and its factor to the internal unit of its dimension.
struct UnitInfo {
  std::string_view symbol;
  Dimension dimension;
  double to_internal;
};

/// The unit with that symbol ("kPa", "µm", "um", ...), or nothing.
std::optional<UnitInfo> find_unit(std::string_view symbol);
/// All unit symbols of a dimension, for messages ("nm, um, µm, mm, m").
std::string units_of(Dimension d);

/// The value of a quantity string "<number> <unit>" in internal units, checked against the
/// expected dimension. On failure returns nothing and says why in `why`.
std::optional<double> parse_quantity(std::string_view text, Dimension expected, std::string* why);

/// Shortest decimal text that reads back to exactly the same double.
std::string format_double(double value);
/// "<value> <internal unit>", reading back to the same value.
std::string format_quantity(double internal_value, Dimension d);
/// "<value> <internal unit>" to `significant` digits: for values a message derives (a shift per
/// step), which the user never wrote and needs no more digits of than the limits they did.
std::string format_rounded(double internal_value, Dimension d, int significant = 3);

}  // namespace filosim
