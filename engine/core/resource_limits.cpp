#include "engine/core/resource_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <unistd.h>

namespace sar {

std::int64_t grid_cells_for(double width, double height, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(width) || !std::isfinite(height)) return -1;
  // As GridGeometry::spanning counts: at least one cell each way.
  const double w = std::max(1.0, std::ceil(width / resolution - 1e-9));
  const double h = std::max(1.0, std::ceil(height / resolution - 1e-9));
  const double cells = w * h;
  if (!std::isfinite(cells) || cells >= 9.2e18) return -1;
  return static_cast<std::int64_t>(w) * static_cast<std::int64_t>(h);
}

std::int64_t network_parameters_for(const std::vector<int>& layers) {
  if (layers.size() < 2) return -1;
  std::int64_t count = 0;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    if (layers[l] <= 0) return -1;
    if (l == 0) continue;
    // Each term is below 2^62, but a list can hold enough of them to overflow.
    const std::int64_t term = (std::int64_t{layers[l - 1]} + 1) * layers[l];
    if (term > std::numeric_limits<std::int64_t>::max() - count) return -1;
    count += term;
  }
  return count;
}

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
}

std::string with_commas(std::int64_t n) {
  // The magnitude as unsigned: -INT64_MIN does not fit an int64_t.
  const std::uint64_t magnitude =
      n < 0 ? ~static_cast<std::uint64_t>(n) + 1 : static_cast<std::uint64_t>(n);
  std::string digits = std::to_string(magnitude);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

std::string describe_bytes(double bytes) {
  char buf[32];
  if (bytes >= 1024.0 * 1024.0 * 1024.0)
    std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  else
    std::snprintf(buf, sizeof buf, "%.0f MiB", bytes / (1024.0 * 1024.0));
  return buf;
}

}  // namespace sar
