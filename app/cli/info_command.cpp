// SCAFFOLD: replaced by the helper that owns 'rigscope-cli info'.
#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"

namespace rigscope::cli {

int runInfo(const QStringList&)
{
    printError(QStringLiteral("info: not built yet"));
    return ExitFailure;
}

} // namespace rigscope::cli
