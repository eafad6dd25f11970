// SCAFFOLD: replaced by the helper that owns 'rigscope-cli optimize'.
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

namespace rigscope::cli {

int runOptimize(const QStringList&)
{
    printError(QStringLiteral("optimize: not built yet"));
    return ExitFailure;
}

} // namespace rigscope::cli
