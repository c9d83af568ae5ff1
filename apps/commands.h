// The command line: CLI11 flags mapped onto the command functions of
// apps/commands/commands.h.
#pragma once
#include <CLI/CLI.hpp>

namespace rotoraero {
// Adds every subcommand to `app`; the one parsed runs from its callback and stores its
// exit status (apps/commands/exit_status.h) in `*status`.
void RegisterCommands(CLI::App& app, int* status);
}  // namespace rotoraero
