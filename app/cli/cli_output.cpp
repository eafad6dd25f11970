#include "app/cli/cli_output.h"

#include "app/cli/cli_command.h"
#include "app/cli/command_streams.h"

#include <QCoreApplication>

#include <cstdio>

namespace rigscope::cli {

void printError(const QString& message)
{
    // One line: newlines inside a message would break scripts that read the first line.
    QString line = message;
    line.replace(QLatin1Char('\n'), QLatin1Char(' '));
    std::fprintf(commandErr(), "rigscope-cli: %s\n", line.toUtf8().constData());
}

void printError(const Error& error)
{
    printError(QString::fromStdString(error.toString()));
}

void printOut(const QString& text)
{
    const QByteArray utf8 = text.toUtf8();
    std::fwrite(utf8.constData(), 1, static_cast<std::size_t>(utf8.size()), commandOut());
}

void printJson(const QJsonObject& object)
{
    const QByteArray json = QJsonDocument(object).toJson(QJsonDocument::Indented);
    std::fwrite(json.constData(), 1, static_cast<std::size_t>(json.size()), commandOut());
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
