#pragma once
// Output helpers shared by the subcommands, so every command words errors and parses options alike.

#include "core/common/result.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <glm/glm.hpp>

namespace rigscope::cli {

// "rigscope-cli: <message>" on stderr, one line.
void printError(const QString& message);
void printError(const Error& error);

// Writes text to stdout as UTF-8.
void printOut(const QString& text);
// Writes the JSON document to stdout (indented), with a trailing newline.
void printJson(const QJsonObject& object);

// Parses `arguments` (as given to a runX function) with `parser`, after adding --help. On a parse error
// prints it and returns ExitUsage; on --help prints `parser.helpText()` and returns ExitOk; otherwise
// returns -1 and the caller goes on. `commandName` appears in the help ("rigscope-cli info").
int parseArguments(QCommandLineParser& parser, const QString& commandName, const QStringList& arguments);

QJsonArray toJson(const glm::vec3& v);

} // namespace rigscope::cli
