// Each subcommand of `fixdec` registers itself on the root CLI11 app. When its subcommand is
// chosen, `action` is set to the function that runs it and returns the process exit code:
// 0 clean, 1 violations found, 2 bad input or usage, 3 internal error.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace fixdec::app {

using CommandAction = std::function<int()>;

void register_run(CLI::App& root, CommandAction& action);
void register_certify(CLI::App& root, CommandAction& action);
void register_queries(CLI::App& root, CommandAction& action);
void register_fuzz(CLI::App& root, CommandAction& action);
void register_report(CLI::App& root, CommandAction& action);

// The command line as typed, for reproduction records ("fixdec run ... --frames 12").
const std::string& invocation();
void set_invocation(int argc, char** argv);

}  // namespace fixdec::app
