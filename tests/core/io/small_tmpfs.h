#pragma once
// A small tmpfs mounted for one test, so that writes can run out of space for real. Mounting needs root
// (or CAP_SYS_ADMIN); where it is not possible, mounted() is false and the test skips. Unmounted on
// destruction.

#include <QProcess>
#include <QString>
#include <QTemporaryDir>

namespace rigscope::test {

class SmallTmpfs {
public:
    explicit SmallTmpfs(const QString& size = QStringLiteral("64k"))
    {
        if (!m_dir.isValid())
            return;
        QProcess mount;
        mount.start(QStringLiteral("mount"),
                    {QStringLiteral("-t"), QStringLiteral("tmpfs"), QStringLiteral("-o"),
                     QStringLiteral("size=") + size, QStringLiteral("rigscope-test"), m_dir.path()});
        m_mounted = mount.waitForFinished(10000) && mount.exitStatus() == QProcess::NormalExit && mount.exitCode() == 0;
    }
    ~SmallTmpfs()
    {
        if (m_mounted)
            QProcess::execute(QStringLiteral("umount"), {m_dir.path()});
    }
    SmallTmpfs(const SmallTmpfs&) = delete;
    SmallTmpfs& operator=(const SmallTmpfs&) = delete;

    bool mounted() const { return m_mounted; }
    QString path() const { return m_dir.path(); }
    QString filePath(const QString& name) const { return m_dir.filePath(name); }

private:
    QTemporaryDir m_dir;
    bool m_mounted = false;
};

} // namespace rigscope::test
