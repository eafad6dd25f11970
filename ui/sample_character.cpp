#include "ui/sample_character.h"

#include <QDir>
#include <QFileInfo>

namespace rigscope::ui {

QString findSampleCharacter(const QString& applicationDir, const QString& compiledFallback)
{
    const QDir dir(applicationDir);
    const QString candidates[] = {
        dir.filePath(QLatin1String(kSampleFileName)),
        dir.filePath(QStringLiteral("../share/rigscope/") + QLatin1String(kSampleFileName)),
        compiledFallback,
    };
    for (const QString& candidate : candidates) {
        if (!candidate.isEmpty() && QFileInfo(candidate).isFile())
            return QDir::cleanPath(QFileInfo(candidate).absoluteFilePath());
    }
    return {};
}

} // namespace rigscope::ui
