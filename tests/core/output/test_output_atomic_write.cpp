// writeFileAtomically (core/output/atomic_write.h), the one writer behind every export: new files, replaced
// files, a destination symlink replaced (not written through), the temporary file's name, every way the
// destination can be unwritable, and a disk that is really full (a 64 kB tmpfs, when
// the test may mount one). After a failure the destination is as it was and no temporary file is left.
#include "core/output/atomic_write.h"
#include "core/output/temporary_files.h"
#include "tests/core/io/small_tmpfs.h"
#include "tests/core/io/file_checks.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace rigscope;
using namespace rigscope::test;

namespace {

mode_t modeOf(const QString& path)
{
    struct stat status {};
    return ::stat(path.toLocal8Bit().constData(), &status) == 0 ? (status.st_mode & 07777) : 0;
}

} // namespace

class TestOutputAtomicWrite : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void writesANewFileWithTheUsualPermissions()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("new.bin"));
        const mode_t mask = ::umask(022);
        ::umask(mask);
        QVERIFY(writeFileAtomically(path.toStdString(), "hello").ok());
        QCOMPARE(readAll(path), QByteArray("hello"));
        QCOMPARE(modeOf(path), mode_t(0666) & ~mask);
        QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("new.bin")});
    }

    void replacesAFileKeepingItsPermissions()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("old.bin"));
        QVERIFY(writeFile(path, "old contents"));
        QCOMPARE(::chmod(path.toLocal8Bit().constData(), 0640), 0);
        QVERIFY(writeFileAtomically(path.toStdString(), "new").ok());
        QCOMPARE(readAll(path), QByteArray("new"));
        QCOMPARE(modeOf(path), mode_t(0640));
        QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("old.bin")});
    }

    void replacesASymbolicLinkInsteadOfWritingThroughIt()
    {
        QTemporaryDir dir;
        const QString target = dir.filePath(QStringLiteral("target.bin"));
        const QString link = dir.filePath(QStringLiteral("link.bin"));
        QVERIFY(writeFile(target, "old"));
        QVERIFY(QFile::link(target, link));
        QVERIFY(writeFileAtomically(link.toStdString(), "new").ok());
        QVERIFY(!QFileInfo(link).isSymLink());
        QCOMPARE(readAll(link), QByteArray("new"));
        QCOMPARE(readAll(target), QByteArray("old"));
        QCOMPARE(entries(dir.path()), (QStringList{QStringLiteral("link.bin"), QStringLiteral("target.bin")}));
    }

    void replacesASymbolicLinkToNothing()
    {
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("dangling.json"));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("nowhere/x.json")), link));
        QVERIFY(writeFileAtomically(link.toStdString(), "new").ok());
        QVERIFY(!QFileInfo(link).isSymLink());
        QCOMPARE(readAll(link), QByteArray("new"));
    }

    void temporaryFilesHaveTheDocumentedName_data()
    {
        QTest::addColumn<QString>("destination");
        QTest::addColumn<QString>("temporary");
        QTest::newRow("in a folder") << "out/model.glb"
                                     << "out/.model.glb.rigscope-XXXXXX";
        QTest::newRow("a bare name") << "model.glb"
                                     << ".model.glb.rigscope-XXXXXX";
        QTest::newRow("a name too long to take the marker")
            << QString(250, QLatin1Char('n')) << QLatin1Char('.') + QString(238, QLatin1Char('n')) + ".rigscope-XXXXXX";
    }

    void temporaryFilesHaveTheDocumentedName()
    {
        QFETCH(QString, destination);
        QFETCH(QString, temporary);
        QCOMPARE(QString::fromStdString(temporaryNameTemplate(destination.toStdString())), temporary);
    }

    void aVeryLongNameIsStillWritten()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QString(250, QLatin1Char('n')));
        QVERIFY(writeFileAtomically(path.toStdString(), "data").ok());
        QCOMPARE(readAll(path), QByteArray("data"));
        QCOMPARE(entries(dir.path()).size(), 1);
    }

    void unwritableDestinationsFailAndTouchNothing_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("message");
        QTest::newRow("a directory") << "directory"
                                     << "cannot write: is a directory";
        QTest::newRow("a missing folder") << "missing"
                                          << "cannot write: No such file or directory";
        QTest::newRow("a FIFO") << "fifo"
                                << "cannot write: not a regular file";
        QTest::newRow("an empty name") << "empty"
                                       << "cannot write: empty file name";
    }

    void unwritableDestinationsFailAndTouchNothing()
    {
        QFETCH(QString, kind);
        QFETCH(QString, message);
        QTemporaryDir dir;
        QString path = dir.filePath(QStringLiteral("out.bin"));
        if (kind == QLatin1String("directory"))
            QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("out.bin")));
        else if (kind == QLatin1String("missing"))
            path = dir.filePath(QStringLiteral("no/such/folder/out.bin"));
        else if (kind == QLatin1String("fifo"))
            QCOMPARE(::mkfifo(path.toLocal8Bit().constData(), 0600), 0);
        else
            path.clear();
        const QStringList before = entries(dir.path());
        Result<void> written = writeFileAtomically(path.toStdString(), "data");
        QVERIFY(!written.ok());
        QCOMPARE(written.error().file, path.toStdString());
        QCOMPARE(QString::fromStdString(written.error().message), message);
        QCOMPARE(entries(dir.path()), before);
    }

    void aReadOnlyFolderFailsWithTheSystemsReason()
    {
        if (::geteuid() == 0)
            QSKIP("running as root: permissions do not apply (tests/cli/robustness runs this as 'nobody')");
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("old.bin"));
        QVERIFY(writeFile(path, "old"));
        QCOMPARE(::chmod(dir.path().toLocal8Bit().constData(), 0555), 0);
        Result<void> written = writeFileAtomically(path.toStdString(), "new");
        ::chmod(dir.path().toLocal8Bit().constData(), 0755);
        QVERIFY(!written.ok());
        QCOMPARE(QString::fromStdString(written.error().message), QStringLiteral("cannot write: Permission denied"));
        QCOMPARE(readAll(path), QByteArray("old"));
        QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("old.bin")});
    }

    void aFullDiskFailsAndKeepsTheOldFile_data()
    {
        QTest::addColumn<int>("bytes");
        QTest::newRow("larger than the disk") << (1 << 20);
        QTest::newRow("just over the free space") << (80 << 10);
    }

    void aFullDiskFailsAndKeepsTheOldFile()
    {
        QFETCH(int, bytes);
        SmallTmpfs disk;
        if (!disk.mounted())
            QSKIP("cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN)");
        const QString path = disk.filePath(QStringLiteral("profile.json"));
        QVERIFY(writeFile(path, "a good file"));
        Result<void> written = writeFileAtomically(path.toStdString(), std::string(std::size_t(bytes), 'x'));
        QVERIFY(!written.ok());
        QCOMPARE(written.error().file, path.toStdString());
        QCOMPARE(QString::fromStdString(written.error().message),
                 QStringLiteral("cannot write: No space left on device"));
        QCOMPARE(readAll(path), QByteArray("a good file"));
        QCOMPARE(entries(disk.path()), QStringList{QStringLiteral("profile.json")});
    }
};

QTEST_GUILESS_MAIN(TestOutputAtomicWrite)
#include "test_output_atomic_write.moc"
