// SCAFFOLD: replaced by the helper that owns 'rigscope-cli bounds'.
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

namespace rigscope::cli {

int runBounds(const QStringList&)
{
    printError(QStringLiteral("bounds: not built yet"));
    return ExitFailure;
}

} // namespace rigscope::cli
