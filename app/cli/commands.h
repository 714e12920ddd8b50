#pragma once
/// The subcommands of `sar`, one add_* per file in app/cli.

#include <CLI/CLI.hpp>

namespace sar::cli {

/// sar render
void add_render_command(CLI::App& app);
/// sar sense
void add_sense_command(CLI::App& app);
/// sar drive
void add_drive_command(CLI::App& app);
/// sar train
void add_train_command(CLI::App& app);
/// sar eval
void add_eval_command(CLI::App& app);
/// sar demo
void add_demo_command(CLI::App& app);
/// sar experiment paper, generalise, noise and run (and the internal workers, sar experiment
/// worker and run-one)
void add_experiment_command(CLI::App& app);
/// sar experiment generalise (app/cli/generalise_command.cpp), under `experiment`
void add_generalise_command(CLI::App& experiment);
/// sar experiment noise (a subcommand of experiment).
void add_noise_command(CLI::App& experiment);
/// sar experiment run SPEC (app/cli/spec_command.cpp) and its hidden run-one, under `experiment`.
void add_spec_commands(CLI::App& experiment);
/// sar bench
void add_bench_command(CLI::App& app);
/// sar gui (app/gui/gui_command.cpp)
void add_gui_command(CLI::App& app);
/// sar world generate
void add_world_command(CLI::App& app);
/// sar calibrate detector.
void add_calibrate_command(CLI::App& app);
/// sar calibrate physics (app/cli/calibrate_physics.cpp), under `calibrate`.
void add_calibrate_physics_command(CLI::App& calibrate);

}  // namespace sar::cli
