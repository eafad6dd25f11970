// printableText: what acts on a terminal or on the reading order is escaped, everything else kept as it
// is (issue 18, "Printable text").
#include "core/common/printable_text.h"

#include <QTest>

using namespace rigscope;

class TestPrintableText : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void escapes_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QByteArray>("shown");
        QTest::newRow("plain") << QByteArray("mixamorig:Hips %1") << QByteArray("mixamorig:Hips %1");
        QTest::newRow("ESC, CR, BEL, LF")
            << QByteArray("a\x1b[2Jb\rc\x07\n") << QByteArray("a\\x1b[2Jb\\x0dc\\x07\\x0a");
        QTest::newRow("NUL and DEL") << QByteArray("a\0b\x7f", 4) << QByteArray("a\\x00b\\x7f");
        QTest::newRow("C1 control (CSI, NEL)") << QByteArray("\xc2\x9b"
                                                             "31m\xc2\x85")
                                               << QByteArray("\\u009b31m\\u0085");
        QTest::newRow("bidi override and isolates") << QByteArray("x\xe2\x80\xae"
                                                                  "y\xe2\x81\xa6z\xe2\x81\xa9")
                                                    << QByteArray("x\\u202ey\\u2066z\\u2069");
        QTest::newRow("marks and line separator")
            << QByteArray("\xe2\x80\x8e\xe2\x80\x8f\xd8\x9c\xe2\x80\xa8") << QByteArray("\\u200e\\u200f\\u061c\\u2028");
        QTest::newRow("other non-ASCII kept") << QByteArray("\xc3\x9cn\xc3\xaf \xe9\xaa\xa8 \xf0\x9f\x98\x80")
                                              << QByteArray("\xc3\x9cn\xc3\xaf \xe9\xaa\xa8 \xf0\x9f\x98\x80");
        QTest::newRow("not UTF-8") << QByteArray("a\xff\xc3(\xed\xa0\x80") << QByteArray("a\\xff\\xc3(\\xed\\xa0\\x80");
    }

    void escapes()
    {
        QFETCH(QByteArray, text);
        QFETCH(QByteArray, shown);
        const std::string out = printableText(std::string_view(text.constData(), std::size_t(text.size())));
        QCOMPARE(QByteArray::fromStdString(out), shown);
    }

    void qstringOverloadHasNoLimit()
    {
        const QString longName = QString(300, QLatin1Char('x')) + QChar(0x202e);
        QCOMPARE(printableText(longName), QString(300, QLatin1Char('x')) + QStringLiteral("\\u202e"));
    }

    // A long value is cut between characters and escapes, never inside one.
    void cutsWholeCharacters()
    {
        QCOMPARE(printableText("ab\x1b"
                               "cd",
                               4),
                 std::string("ab..."));
        QCOMPARE(printableText("ab\xc3\x9c"
                               "cd",
                               3),
                 std::string("ab..."));
        QCOMPARE(printableText("abc", 3), std::string("abc"));
    }
};

QTEST_GUILESS_MAIN(TestPrintableText)
#include "test_printable_text.moc"
