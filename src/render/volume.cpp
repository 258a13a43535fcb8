#include "render/volume.h"

#include <algorithm>
#include <limits>

namespace filosim {

double volume_sum(const Volume& v) {
  double sum = 0.0;
  for (float x : v.values()) sum += x;
  return sum;
}

float volume_max(const Volume& v) {
  float m = -std::numeric_limits<float>::infinity();
  for (float x : v.values()) m = std::max(m, x);
  return m;
}

}  // namespace filosim
