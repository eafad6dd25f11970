#pragma once
// Shared by the robustness tests of issue 12 (core/io and the CLI): where the malformed corpus is, and the
// two checks after a failed write: the old file's bytes and the folder's entries.

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>
#include <QStringList>

namespace rigscope::test {

// A file of tests/core/io/malformed.
inline QString corpusFile(const QString& name)
{
    return QStringLiteral(RIGSCOPE_SOURCE_DIR "/tests/core/io/malformed/") + name;
}

// The file's bytes, or "<unreadable>".
inline QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray("<unreadable>");
}

// Every entry of the folder, hidden ones (a leftover temporary file) included, sorted by name.
inline QStringList entries(const QString& folder)
{
    return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
}

} // namespace rigscope::test
