// commands.h — the subcommands of the `synopsis` front.
//
// Each add_*_command registers a CLI11 subcommand and the callback that runs it. Callbacks call
// the library and print; they throw InputError for bad input (exit 2). main.cpp owns exit codes.
#pragma once

#include <CLI/CLI.hpp>

namespace synopsis::cli {

void add_info_command(CLI::App& app);
void add_aspects_command(CLI::App& app);
void add_select_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_diff_command(CLI::App& app);

// Thrown by a command that has finished and already said what went wrong (batch: some clips
// failed, each reported): main exits with `code` and prints nothing more.
struct ExitStatus {
  int code = 1;
};

}  // namespace synopsis::cli
