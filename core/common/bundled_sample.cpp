#include "core/common/bundled_sample.h"

#include <QDir>
#include <QFileInfo>

namespace rigscope {

QString findBundledSample(const QString& applicationDir, const QString& dataDirFromBin)
{
    const QDir bin(applicationDir);
    const QString name = QLatin1String(kSampleCharacterFileName);
    // The installed copy first: a build tree that is also an install prefix must use what was installed.
    for (const QString& candidate : {bin.filePath(dataDirFromBin + QLatin1Char('/') + name), bin.filePath(name)}) {
        const QFileInfo info(candidate);
        if (info.isFile())
            return QDir::cleanPath(info.absoluteFilePath());
    }
    return {};
}

} // namespace rigscope
