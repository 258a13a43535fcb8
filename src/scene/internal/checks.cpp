#include "scene/internal/checks.h"

namespace filosim::scene_internal {
namespace {
bool in_range(double v, bool allow_zero) { return allow_zero ? v >= 0.0 : v > 0.0; }
std::string bound(bool allow_zero) { return allow_zero ? "must be >= 0" : "must be > 0"; }
}  // namespace

double positive_quantity(TableReader& t, std::string_view key, Dimension d, double fallback,
                         bool allow_zero) {
  const auto v = t.quantity(key, d);
  if (!v) return fallback;
  if (!in_range(*v, allow_zero)) {
    t.error(key, bound(allow_zero) + ", found " + format_quantity(*v, d));
    return fallback;
  }
  return *v;
}

double required_positive_quantity(TableReader& t, std::string_view key, Dimension d) {
  const auto v = t.quantity(key, d, true);
  if (!v) return 0.0;
  if (!(*v > 0.0)) {
    t.error(key, "must be > 0, found " + format_quantity(*v, d));
    return 0.0;
  }
  return *v;
}

double bounded_number(TableReader& t, std::string_view key, double fallback, double lo, double hi,
                      bool open_lo, bool open_hi) {
  const auto v = t.number(key);
  if (!v) return fallback;
  const bool ok = (open_lo ? *v > lo : *v >= lo) && (open_hi ? *v < hi : *v <= hi);
  if (!ok) {
    t.error(key, "must be in " + std::string(open_lo ? "(" : "[") + format_double(lo) + ", " +
                     format_double(hi) + (open_hi ? ")" : "]") + ", found " + format_double(*v));
    return fallback;
  }
  return *v;
}

int integer_at_least(TableReader& t, std::string_view key, int fallback, int minimum,
                     bool required) {
  const auto v = t.integer(key, required);
  if (!v) return fallback;
  if (*v < minimum || *v > 1'000'000'000) {
    t.error(key,
            "must be an integer >= " + std::to_string(minimum) + ", found " + std::to_string(*v));
    return fallback;
  }
  return static_cast<int>(*v);
}

Range positive_range(TableReader& t, std::string_view key, Dimension d, Range fallback,
                     bool required, bool allow_zero) {
  const auto r = t.range(key, d, required);
  if (!r) return fallback;
  if (!in_range(r->min, allow_zero)) {
    t.error(key, bound(allow_zero) + ", found " + format_quantity(r->min, d));
    return fallback;
  }
  return *r;
}

}  // namespace filosim::scene_internal
