#pragma once
// The subcommands of rigscope-cli. Each takes its own arguments (without the program and subcommand
// names), writes its output to stdout and its one-line errors to stderr, and returns the exit code.

#include <QStringList>

namespace rigscope::cli {

// Documented exit codes, shared by every subcommand.
enum ExitCode : int {
    ExitOk = 0,
    ExitFailure = 1,      // an operation failed after the input was read (e.g. the output could not be written)
    ExitUsage = 2,        // bad usage: unknown option, missing argument, impossible value
    ExitInvalidInput = 3, // an input file is unreadable or invalid
};

int runInfo(const QStringList& arguments);
int runMap(const QStringList& arguments);
int runBounds(const QStringList& arguments);
int runOptimize(const QStringList& arguments);

} // namespace rigscope::cli
