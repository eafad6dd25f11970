// Robustness: a few hundred deterministic mutations of a valid GLB (byte flips, overwritten words,
// truncations). Every load must return, ok or with an error; none may crash or hang.
#include "tests/core/io/io_fixtures.h"

#include "core/io/character_import.h"
#include "core/rig/validate.h"

#include <QTemporaryDir>
#include <QtTest>

#include <random>

using namespace rigscope;
using namespace rigscope::test;

class TestIoFuzz : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void mutatedFilesNeverCrash_data()
    {
        QTest::addColumn<bool>("secondMesh");
        QTest::newRow("one mesh") << false;
        QTest::newRow("two meshes, sparse-free, eight influences") << true;
    }

    void mutatedFilesNeverCrash()
    {
        QFETCH(bool, secondMesh);
        FixtureSpec spec;
        spec.secondMesh = secondMesh;
        spec.eightInfluences = secondMesh;
        spec.embeddedPng = secondMesh;
        const QByteArray original = fixtureGlb(spec);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("mutant.glb"));
        std::mt19937 random(secondMesh ? 7u : 3u); // fixed seeds: failures reproduce
        int accepted = 0, refused = 0;
        for (int round = 0; round < 200; ++round) {
            QByteArray bytes = original;
            const int kind = round % 4;
            if (kind == 0) {
                // a few random bytes anywhere
                for (int k = 0; k < 1 + int(random() % 8); ++k)
                    bytes[qsizetype(random() % std::uint32_t(bytes.size()))] = char(random());
            } else if (kind == 1) {
                // one 32-bit word overwritten by an extreme value (lengths, counts, offsets)
                static const std::uint32_t extremes[] = {0, 1, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0xFFFFFFF8};
                const qsizetype at = qsizetype(random() % std::uint32_t(bytes.size() - 4)) & ~qsizetype(3);
                const std::uint32_t v = extremes[random() % 6];
                std::memcpy(bytes.data() + at, &v, 4);
            } else if (kind == 2) {
                bytes.truncate(qsizetype(random() % std::uint32_t(bytes.size())));
            } else {
                // digits in the JSON chunk changed: indices, counts and offsets become other numbers
                const QByteArray json = glbJson(bytes);
                QByteArray edited = json;
                for (int k = 0; k < 4; ++k) {
                    const qsizetype at = qsizetype(random() % std::uint32_t(edited.size()));
                    if (edited[at] >= '0' && edited[at] <= '9')
                        edited[at] = char('0' + random() % 10);
                    else if (edited[at] == ',' || edited[at] == ']' || edited[at] == '}')
                        edited.insert(at, QByteArray::number(qint64(random()) * 4096));
                }
                bytes = makeGlb(edited, glbBin(bytes));
            }
            QVERIFY(writeFile(path, bytes));
            Result<Character> loaded = loadCharacter(path.toStdString());
            if (loaded.ok()) {
                // What the importer accepts is a model every consumer may trust.
                ++accepted;
                const Result<void> valid = validate(*loaded);
                QVERIFY2(valid.ok(), valid ? "" : valid.error().toString().c_str());
            } else {
                // A refusal is one line that names the file and says what is wrong.
                ++refused;
                const Error& error = loaded.error();
                QCOMPARE(QString::fromStdString(error.file), path);
                QVERIFY(!error.message.empty());
                QVERIFY(error.toString().find('\n') == std::string::npos);
            }
        }
        // Both outcomes occur: mutations that keep the file valid (digits in unused places, bytes in the padding)
        // and ones that break it.
        QVERIFY(accepted > 0);
        QVERIFY(refused > 0);
    }
};

QTEST_GUILESS_MAIN(TestIoFuzz)
#include "test_io_fuzz.moc"
