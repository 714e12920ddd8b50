#pragma once
/// The `sar` command line: subcommand registry and the error/exit-status boundary.

namespace sar::cli {

/// Parses argv, runs the chosen subcommand, and maps errors to exit statuses:
/// 0 success, 2 bad usage or bad input ("error: ..."), 1 runtime failure.
int run(int argc, char** argv);

}  // namespace sar::cli
