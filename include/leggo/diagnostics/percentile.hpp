#pragma once
// One rule for every percentile leggo reports (loop jitter, command age,
// tick times): nearest rank on the sorted values, index round(p·(n − 1)),
// so p = 0 is the minimum, 0.5 the median (upper of two), 1 the maximum.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace leggo::diagnostics {

/// p in [0, 1]; 0 for no values. Takes a copy to sort.
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::round(std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1));
  return values[static_cast<std::size_t>(rank)];
}

}  // namespace leggo::diagnostics
