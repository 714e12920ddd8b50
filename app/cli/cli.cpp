#include "app/cli/cli.h"

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "engine/core/error.h"
#include "engine/core/unfinished_outputs.h"

namespace sar::cli {
namespace {

/// The one line of a failure: its message, its control characters escaped, and where the
/// outputs of a run that did not finish went.
void print_error(const std::string& message) {
  std::cerr << "error: " << one_line(message + unfinished_outputs_note()) << "\n";
}

}  // namespace

int run(int argc, char** argv) {
  install_signal_handlers();
  CLI::App app{"sar: reinforcement-learning robot search and rescue (simulator and trainer)",
               "sar"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sar 0.1.0");
  add_render_command(app);
  add_sense_command(app);
  add_drive_command(app);
  add_train_command(app);
  add_eval_command(app);
  add_demo_command(app);
  add_bench_command(app);
  add_experiment_command(app);
  add_gui_command(app);
  add_world_command(app);
  add_calibrate_command(app);
  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    print_error(std::string("unknown subcommand '") + argv[1] + "' (expected one of: " + names +
                ")");
    return 2;
  }
  // A subcommand with subcommands of its own (`sar experiment paper`) names them the same way.
  if (known && argc > 2 && argv[2][0] != '-') {
    const CLI::App* parent = app.get_subcommand(argv[1]);
    std::string listed;
    bool found = false;
    for (const CLI::App* sub : parent->get_subcommands({})) {
      if (!sub->get_group().empty()) listed += (listed.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->get_name() == argv[2];
    }
    if (!parent->get_subcommands({}).empty() && !found) {
      print_error(std::string("unknown ") + argv[1] + " '" + argv[2] +
                  "' (expected one of: " + listed + ")");
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const ExitStatus& e) {
    return e.status;
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    // A subcommand's --help is raised as CallForHelp too, caught above; what is left is misuse.
    print_error(e.what());
    return 2;
  } catch (const InputError& e) {
    print_error(e.what());
    return 2;
  } catch (const RuntimeFailure& e) {
    print_error(e.what());
    return 1;
  } catch (const LogicError& e) {
    print_error(std::string("internal error (a bug in sar, please report it): ") + e.what());
    return 1;
  } catch (const std::exception& e) {
    print_error(std::string("internal failure: ") + e.what());
    return 1;
  }
  return 0;
}

}  // namespace sar::cli
