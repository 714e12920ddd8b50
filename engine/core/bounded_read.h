#pragma once
/// read_up_to: reads a file in chunks, never past a limit, so an endless or huge input
/// (/dev/zero, a disk image passed by mistake) costs at most the limit, not all memory.

#include <cstddef>
#include <cstdio>
#include <string>

namespace sar {

/// Appends what `file` holds to `out` until its end or until `out` holds `limit` bytes;
/// false on a read error. Readers pass their cap + 1: a result longer than the cap is too long.
bool read_up_to(std::FILE* file, std::size_t limit, std::string& out);

}  // namespace sar
