// rigscope-cli: the headless companion of RigScope. Dispatches to one subcommand, run over one file or,
// through the batch layer, over many files in parallel.

#include "app/cli/batch.h"
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

#include "core/output/temporary_files.h"

#include <QCoreApplication>

#include <cstdio>

namespace {

const char* const kUsage =
    "Usage: rigscope-cli <command> [options] FILE|FOLDER...\n"
    "\n"
    "Commands:\n"
    "  info      summary of a character: nodes, skins, meshes, clips, warnings\n"
    "  map       map the bones onto the humanoid taxonomy; import/export mapping profiles\n"
    "  bounds    live bounding volumes of the skinned mesh per frame and per clip\n"
    "  optimize  keyframe reduction statistics, and an optimized copy of the file\n"
    "\n"
    "Every command takes several files and folders (searched for .gltf and .glb) and runs them in\n"
    "parallel (--jobs N, --output-dir DIR, --json for JSON Lines); --sample adds the installed sample.\n"
    "Run 'rigscope-cli <command> --help' for the options of a command.\n"
    "Exit codes: 0 success, 1 failure while writing, 2 bad usage, 3 unreadable or invalid input;\n"
    "for several files, the highest of them.\n";

// Everything but the final check of stdout, which main() does whatever the command returned.
int run(const QStringList& arguments)
{
    QStringList args = arguments;
    if (args.isEmpty()) {
        std::fputs(kUsage, stderr);
        return rigscope::cli::ExitUsage;
    }
    const QString command = args.takeFirst();
    if (command == QLatin1String("--help") || command == QLatin1String("-h") || command == QLatin1String("help")) {
        std::fputs(kUsage, stdout);
        return rigscope::cli::ExitOk;
    }
    if (command == QLatin1String("--version") || command == QLatin1String("-v")) {
        std::printf("rigscope-cli %s\n", RIGSCOPE_VERSION);
        return rigscope::cli::ExitOk;
    }

    using rigscope::cli::BatchCommand;
    const QStringList optimizeOutput{QStringLiteral("o"), QStringLiteral("output")};
    const BatchCommand commands[] = {
        {QStringLiteral("info"), rigscope::cli::runInfo, {}, false},
        {QStringLiteral("map"),
         rigscope::cli::runMap,
         {{QStringLiteral("export-profile")},
          {QStringLiteral("write-extras")},
          {QStringLiteral("write-vrm")},
          {QStringLiteral("export-unity")},
          {QStringLiteral("export-godot")}},
         false},
        {QStringLiteral("bounds"), rigscope::cli::runBounds, {}, false},
        {QStringLiteral("optimize"), rigscope::cli::runOptimize, {optimizeOutput}, true},
    };
    for (const BatchCommand& candidate : commands)
        if (candidate.name == command)
            return rigscope::cli::runBatchable(candidate, args, QCoreApplication::applicationDirPath(),
                                               QStringLiteral(RIGSCOPE_DATA_DIR_FROM_BIN));

    rigscope::cli::printError(QStringLiteral("unknown command '%1' (try 'rigscope-cli --help')").arg(command));
    return rigscope::cli::ExitUsage;
}

} // namespace

int main(int argc, char** argv)
{
    // Before any thread starts: a stopped write leaves no temporary file, a closed pipe ends the run quietly.
    rigscope::installInterruptCleanup(rigscope::PipeSignal::ExitQuietly);
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rigscope-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(RIGSCOPE_VERSION));

    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    return rigscope::cli::finishStandardOutput(run(args));
}
