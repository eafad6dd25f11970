#include "app/cli/cli_output.h"

#include "app/cli/cli_command.h"
#include "app/cli/command_streams.h"
#include "core/common/printable_text.h"

#include <QCoreApplication>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace rigscope::cli {

namespace {

std::atomic<int> g_stdoutError{0}; // errno of the first failed write to stdout (batch workers write too)

// To the command's stdout: the process's, or the per-thread capture of a batch run (app/cli/batch.h).
void writeOut(const char* data, std::size_t size)
{
    std::FILE* out = commandOut();
    int none = 0;
    if (std::fwrite(data, 1, size, out) != size && out == stdout)
        g_stdoutError.compare_exchange_strong(none, errno != 0 ? errno : EIO);
}

} // namespace

void printError(const QString& message)
{
    // One line: newlines inside a message would break scripts that read the first line. Other control
    // bytes (a NUL from a file name would end the line early in C output) are shown as \xNN.
    QString spaced = message;
    spaced.replace(QLatin1Char('\n'), QLatin1Char(' ')).replace(QLatin1Char('\r'), QLatin1Char(' '));
    const QByteArray utf8 = spaced.toUtf8();
    const std::string line =
        "rigscope-cli: " + printableText(std::string_view(utf8.constData(), std::size_t(utf8.size())), SIZE_MAX) + "\n";
    std::fwrite(line.data(), 1, line.size(), commandErr());
}

void printError(const Error& error)
{
    printError(QString::fromStdString(error.toString()));
}

QString printable(std::string_view text)
{
    return QString::fromStdString(printableText(text, SIZE_MAX));
}

QString printable(const QString& text)
{
    return printableText(text);
}

void printOut(const QString& text)
{
    const QByteArray utf8 = text.toUtf8();
    writeOut(utf8.constData(), static_cast<std::size_t>(utf8.size()));
}

void printJson(const QJsonObject& object)
{
    const QByteArray json = QJsonDocument(object).toJson(QJsonDocument::Indented);
    writeOut(json.constData(), static_cast<std::size_t>(json.size()));
}

void printJsonText(const std::string& json)
{
    writeOut(json.data(), json.size());
}

int finishStandardOutput(int exitCode)
{
    errno = 0;
    int none = 0;
    if (std::fflush(stdout) != 0)
        g_stdoutError.compare_exchange_strong(none, errno != 0 ? errno : EIO);
    none = 0;
    if (std::ferror(stdout))
        g_stdoutError.compare_exchange_strong(none, EIO);
    if (g_stdoutError == 0)
        return exitCode;
    printError(QStringLiteral("cannot write to standard output: %1")
                   .arg(QString::fromLocal8Bit(std::strerror(g_stdoutError))));
    return exitCode == ExitOk ? ExitFailure : exitCode;
}

int parseArguments(QCommandLineParser& parser, const QString& commandName, const QStringList& arguments)
{
    const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    parser.addOption(help);
    QStringList withProgram = arguments;
    withProgram.prepend(commandName);
    if (!parser.parse(withProgram)) {
        printError(QStringLiteral("%1: %2").arg(commandName, parser.errorText()));
        return ExitUsage;
    }
    if (parser.isSet(help)) {
        QString text = parser.helpText();
        // QCommandLineParser names the program by argv[0]; name the subcommand instead.
        const qsizetype lineEnd = text.indexOf(QLatin1Char('\n'));
        const QString usage = text.left(lineEnd);
        const qsizetype programEnd = usage.indexOf(QLatin1Char(' '), 7); // after "Usage: <program>"
        text = QStringLiteral("Usage: rigscope-cli ") + commandName + usage.mid(programEnd) + text.mid(lineEnd);
        printOut(text);
        return ExitOk;
    }
    return -1;
}

QJsonArray toJson(const glm::vec3& v)
{
    return QJsonArray{double(v.x), double(v.y), double(v.z)};
}

} // namespace rigscope::cli
