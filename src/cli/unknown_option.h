// unknown_option.h — what to say when a command line holds an option its command does not have.
//
// CLI11 reports every left-over argument at once ("not expected: strip --sytle": the value of a
// mistyped option comes first). The user needs the mistyped option named, and the option they
// probably meant: the command's long option nearest by edit distance (insertions, deletions,
// substitutions and swaps of neighbours each cost 1), offered when it is at most a third of the
// word away.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace synopsis::cli {

// The first argument after the subcommand that starts with '-' and is none of its options (or
// the app's), and the sentence for it: "unknown option --sytle (did you mean --style?)".
std::optional<std::string> unknown_option_message(const CLI::App& app, int argc, char** argv);

// Edit distance with adjacent swaps (optimal string alignment).
int edit_distance(const std::string& a, const std::string& b);

}  // namespace synopsis::cli
