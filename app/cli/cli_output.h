#pragma once
// Output helpers shared by the subcommands, so every command words errors and parses options alike.

#include "core/common/result.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <glm/glm.hpp>

#include <string>
#include <string_view>

namespace rigscope::cli {

// "rigscope-cli: <message>" on stderr, one line.
void printError(const QString& message);
void printError(const Error& error);

// Text from a file or the command line (a name, a path, a finding quoting a name) as a table line shows it:
// control characters and bidirectional overrides escaped (core/common/printable_text.h), no length limit.
// Build lines with it by concatenation or one multi-argument QString::arg: a name holding "%1" passed to
// a chained .arg() would be substituted again.
QString printable(std::string_view text);
QString printable(const QString& text);

// Writes text to stdout as UTF-8. A failed write is remembered for finishStandardOutput.
void printOut(const QString& text);
// Writes the JSON document to stdout (indented), with a trailing newline.
void printJson(const QJsonObject& object);
// Writes JSON text made by a JsonWriter (core/common/json_writer.h) to stdout as it is.
void printJsonText(const std::string& json);

// Flushes stdout and checks that everything written to it arrived (a full disk behind "> file",
// "> /dev/full", a closed pipe). When not, prints "rigscope-cli: cannot write to standard output: <the
// system's reason>" on stderr and returns ExitFailure if `exitCode` was ExitOk; otherwise returns
// `exitCode`. main() calls it once, last.
int finishStandardOutput(int exitCode);

// Parses `arguments` (as given to a runX function) with `parser`, after adding --help. On a parse error
// prints it and returns ExitUsage; on --help prints `parser.helpText()` and returns ExitOk; otherwise
// returns -1 and the caller goes on. `commandName` appears in the help ("rigscope-cli info").
int parseArguments(QCommandLineParser& parser, const QString& commandName, const QStringList& arguments);

QJsonArray toJson(const glm::vec3& v);

} // namespace rigscope::cli
