// rigscope-cli: the headless companion of RigScope. Dispatches to one subcommand per file.

#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

#include <QCoreApplication>

#include <cstdio>

namespace {

const char* const kUsage =
    "Usage: rigscope-cli <command> [options] FILE\n"
    "\n"
    "Commands:\n"
    "  info      summary of a character: nodes, skins, meshes, clips, warnings\n"
    "  map       map the bones onto the humanoid taxonomy; import/export mapping profiles\n"
    "  bounds    live bounding volumes of the skinned mesh per frame and per clip\n"
    "  optimize  keyframe reduction statistics, and an optimized copy of the file\n"
    "\n"
    "Run 'rigscope-cli <command> --help' for the options of a command.\n"
    "Exit codes: 0 success, 1 failure while writing, 2 bad usage, 3 unreadable or invalid input.\n";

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
    if (command == QLatin1String("info"))
        return rigscope::cli::runInfo(args);
    if (command == QLatin1String("map"))
        return rigscope::cli::runMap(args);
    if (command == QLatin1String("bounds"))
        return rigscope::cli::runBounds(args);
    if (command == QLatin1String("optimize"))
        return rigscope::cli::runOptimize(args);

    rigscope::cli::printError(QStringLiteral("unknown command '%1' (try 'rigscope-cli --help')").arg(command));
    return rigscope::cli::ExitUsage;
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rigscope-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(RIGSCOPE_VERSION));

    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    return rigscope::cli::finishStandardOutput(run(args));
}
