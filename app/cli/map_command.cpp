// SCAFFOLD: replaced by the helper that owns 'rigscope-cli map'.
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

namespace rigscope::cli {

int runMap(const QStringList&)
{
    printError(QStringLiteral("map: not built yet"));
    return ExitFailure;
}

} // namespace rigscope::cli
