#pragma once
// The batch layer's reading of a command line (see batch.h): which arguments are the command's own
// options, which are inputs, which are batch options, and, per input file, the arguments of its run.

#include "app/cli/batch.h"

#include "core/output/input_protection.h"

#include <QList>
#include <QSet>
#include <QString>
#include <QStringList>

#include <vector>

namespace rigscope::cli {

struct OutputOption {
    QString name;  // as given, without dashes ("o", "export-profile")
    QString value; // as given
};

struct BatchRequest {
    QStringList commandOptions;  // the command's own options (with their values), for every file
    QList<OutputOption> outputs; // the command's output options, renamed per file in a batch
    QStringList inputs;          // files and folders, in the order given
    QString outputDir;           // --output-dir, empty when absent
    int jobs = 0;                // --jobs; 0 = one per core
    bool json = false;           // --json was given
    bool help = false;           // -h / --help was given
};

// One file of a batch and the arguments that run it. `problem` is set (and arguments empty) for an input
// that yields no file to run, e.g. a folder without any .gltf or .glb.
struct BatchFile {
    QString path;
    QStringList arguments;
    QString problem;
};

// The option names of `command` (without dashes) that take a value, read from its --help.
QSet<QString> optionsTakingValue(const BatchCommand& command, QSet<QString>* allOptions);

// Splits `arguments`. On bad usage prints one line and returns ExitUsage; otherwise returns -1.
int readBatchRequest(const BatchCommand& command, const QStringList& arguments, BatchRequest& request);

// The arguments of a single run of one input (no batch): the options as given, then the input.
QStringList singleRunArguments(const BatchRequest& request);

// Expands folders and names the outputs of every file inside --output-dir (core/output/output_naming.h), then
// creates the folders they need. On bad usage (outputs without --output-dir, two inputs writing the same output,
// an output that is an input of the run or a file one references) prints one line and returns ExitUsage before
// anything is written; otherwise returns -1, fills `files` in input order and `protectedInputs` with every
// input of the run, which stays protected from every output while the caller keeps it.
int planBatch(const BatchCommand& command, const BatchRequest& request, QList<BatchFile>& files,
              std::vector<ProtectedInputPtr>& protectedInputs);

} // namespace rigscope::cli
