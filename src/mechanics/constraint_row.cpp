#include "mechanics/constraint_row.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace filosim {

const char* to_string(ConstraintKind k) {
  switch (k) {
    case ConstraintKind::equality: return "equality";
    case ConstraintKind::contact: return "contact";
  }
  return "?";
}

std::size_t ConstraintKeyHash::operator()(const ConstraintKey& k) const {
  // splitmix64's finaliser on a running combination: cheap and well mixed for small ids.
  auto mix = [](std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  };
  std::uint64_t h = mix(k.component_a);
  h = mix(h ^ k.primitive_a);
  h = mix(h ^ k.component_b);
  h = mix(h ^ k.primitive_b);
  h = mix(h ^ k.row);
  return static_cast<std::size_t>(h);
}

std::vector<std::string> structural_problems(std::span<const ConstraintRow> rows,
                                             std::span<const Eigen::Index> dof_counts) {
  std::vector<std::string> problems;
  const auto n_components = static_cast<int>(dof_counts.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ConstraintRow& row = rows[i];
    auto say = [&](const std::string& what) {
      std::ostringstream s;
      s << "constraint row " << i << " (" << to_string(row.kind) << "): " << what;
      problems.push_back(s.str());
    };
    if (!(row.residual_scale > 0)) say("residual_scale is not > 0");
    if (row.kind == ConstraintKind::contact && row.block >= 0) say("a contact row has a block id");
    if (row.block < -1) say("block id below -1");
    for (const ConstraintEntry& e : row.entries) {
      if (e.component < 0 || e.component >= n_components) {
        say("entry names component " + std::to_string(e.component) + " of " +
            std::to_string(n_components));
      } else if (e.dof < 0 || e.dof >= dof_counts[e.component]) {
        say("entry names DoF " + std::to_string(e.dof) + " of component " +
            std::to_string(e.component) + ", which has " + std::to_string(dof_counts[e.component]));
      }
    }
  }
  return problems;
}

std::vector<int> components_of(std::span<const ConstraintRow> rows,
                               std::span<const Eigen::Index> row_indices) {
  std::vector<int> out;
  for (Eigen::Index i : row_indices) {
    for (const ConstraintEntry& e : rows[i].entries) out.push_back(e.component);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace filosim
