// sar: entry point; the subcommands live in app/cli.
#include "app/cli/cli.h"

int main(int argc, char** argv) { return sar::cli::run(argc, argv); }
