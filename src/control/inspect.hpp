// inspect.hpp: the names of a brain's inspected matrix and vector entries ("C[0][1]", "h[2]"),
// and which entry each stands for; shared by the homeokinetic and the DEP brain.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace playful::control::inspect {

/// Appends "<name>[i][j]" to `names` and {what, i, j} to `entries` for each inspected entry of a
/// rows x cols matrix: all of them with `all`, else the diagonal and the leading block x block.
template <class Entry>
void matrix(std::vector<std::string>& names, std::vector<Entry>& entries, char what,
            const std::string& name, Eigen::Index rows, Eigen::Index cols, bool all,
            Eigen::Index block) {
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j)
      if (all || i == j || (i < block && j < block)) {
        entries.push_back({what, i, j});
        names.push_back(name + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
      }
}

/// Appends "<name>[i]" to `names` and {what, i, 0} to `entries` for every entry of a vector.
template <class Entry>
void vector(std::vector<std::string>& names, std::vector<Entry>& entries, char what,
            const std::string& name, Eigen::Index size) {
  for (Eigen::Index i = 0; i < size; ++i) {
    entries.push_back({what, i, 0});
    names.push_back(name + "[" + std::to_string(i) + "]");
  }
}

}  // namespace playful::control::inspect
