#pragma once
/// Reading input files safely: open_input_file refuses what is not a regular file before it can
/// block (a FIFO would wait for a writer forever) and names why a path cannot be read;
/// read_up_to reads in chunks, never past a limit, so an endless or huge input costs at most the
/// limit, not all memory.

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace sar {

/// An open input file, closed when it goes.
using InputFile = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

/// Opens path for reading; throws sar::InputError "<path>: <why>" for a missing file ("no such
/// file"), a loop of symbolic links, a directory, anything that is not a regular file (a FIFO, a
/// device, a socket: "is not a regular file (a FIFO)") or a file it may not read. `kind` names
/// what the file should have been ("config", "checkpoint") in the messages.
InputFile open_input_file(const std::string& path, std::string_view kind);

/// Appends what `file` holds to `out` until its end or until `out` holds `limit` bytes;
/// false on a read error. Readers pass their cap + 1: a result longer than the cap is too long.
bool read_up_to(std::FILE* file, std::size_t limit, std::string& out);

}  // namespace sar
