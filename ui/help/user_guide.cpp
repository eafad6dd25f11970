#include "ui/help/user_guide.h"

#include <QDir>
#include <QFileInfo>

namespace rigscope::ui {

QString findUserGuide(const QString& applicationDir, const QString& compiledFallback)
{
    const QDir bin(applicationDir);
    const QString candidates[] = {
        bin.filePath(QStringLiteral("README.md")),
        bin.filePath(QStringLiteral("../share/doc/rigscope/README.md")),
        compiledFallback,
    };
    for (const QString& candidate : candidates) {
        if (!candidate.isEmpty() && QFileInfo(candidate).isFile())
            return QFileInfo(candidate).absoluteFilePath();
    }
    return {};
}

QString compiledUserGuidePath()
{
#ifdef RIGSCOPE_SOURCE_README
    return QStringLiteral(RIGSCOPE_SOURCE_README);
#else
    return {};
#endif
}

} // namespace rigscope::ui
