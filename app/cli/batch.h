#pragma once
// Batch runs: one subcommand over several files and folders at once, run in parallel.
//
// The batch layer knows nothing about what a command computes. It runs the command's own function once
// per file, on a pool of worker threads, with that file's stdout and stderr captured (command_streams.h),
// and reports the results in the order the files were given:
//  - folders are searched recursively for .gltf and .glb files (sorted by path; symlinked folders are not
//    followed, so a link cycle cannot loop);
//  - text output: each file's output as the command prints it, its error lines on stderr;
//  - with --json: one JSON object per line (JSON Lines), each with "file"; a file that failed gets a line
//    with "file", "error" (the message) and "exitCode", and the other files still run;
//  - a progress bar on stderr only when stderr is a terminal;
//  - outputs (the command's output options) go to --output-dir DIR under the input's name, always inside DIR
//    (core/output/output_naming.h): the path below the folder given for files found in a folder, the file
//    name for files given directly; the extension is the one of the name given to the option (map
//    --export-profile .json --write-extras .glb). The plan is checked before any file runs: two inputs writing
//    one output, or an output that is an input of the run or a file one references, is bad usage;
//  - the exit code is the worst (highest) of all files: 0 ok, 1 write failure, 2 usage, 3 invalid input.
// One FILE without --output-dir runs the command exactly as a single run always did.
//
// Which options of the command take a value is read from the command's own --help, so the command's
// parser stays the one description of its options.

#include <QString>
#include <QStringList>

namespace rigscope::cli {

using CommandFunction = int (*)(const QStringList& arguments);

struct BatchCommand {
    QString name;        // the subcommand, e.g. "optimize"
    CommandFunction run; // runs one file; writes through printOut/printJson/printError
    // Options that name a file the command writes, each with all its names (e.g. {"o", "output"}).
    QList<QStringList> outputOptions;
    // True when the first output option is implied by --output-dir alone (optimize writes its copy).
    bool firstOutputImplied = false;
};

// Runs `command` with `arguments` (everything after the subcommand name) and returns the exit code.
// Also answers --help (the command's help followed by the batch options). `dataDirFromBin` locates the
// bundled sample for --sample (see core/common/bundled_sample.h).
int runBatchable(const BatchCommand& command, const QStringList& arguments, const QString& applicationDir,
                 const QString& dataDirFromBin);

} // namespace rigscope::cli
