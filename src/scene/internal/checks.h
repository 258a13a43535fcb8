#pragma once
// Range checks of scene values, written so that NaN fails them (`!(x > 0)`).
#include <string>
#include <string_view>

#include "scene/internal/toml_reader.h"

namespace filosim::scene_internal {

/// The value of an optional key that must be > 0 (or >= 0 with allow_zero); the fallback when
/// absent. An out-of-range value is an error and gives the fallback.
double positive_quantity(TableReader& t, std::string_view key, Dimension d, double fallback,
                         bool allow_zero = false);
/// The same for a required key (0 when missing or invalid; the error is recorded).
double required_positive_quantity(TableReader& t, std::string_view key, Dimension d);
/// A dimensionless value in [lo, hi] (open ends where said).
double bounded_number(TableReader& t, std::string_view key, double fallback, double lo, double hi,
                      bool open_lo = false, bool open_hi = false);
/// An integer >= minimum; the fallback when absent.
int integer_at_least(TableReader& t, std::string_view key, int fallback, int minimum,
                     bool required = false);
/// A range whose ends are > 0 (>= 0 with allow_zero).
Range positive_range(TableReader& t, std::string_view key, Dimension d, Range fallback,
                     bool required, bool allow_zero = false);

}  // namespace filosim::scene_internal
