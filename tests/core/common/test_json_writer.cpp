// JsonWriter: its text is JSON that an independent parser (QJsonDocument) reads back to the same values,
// numbers round-trip exactly, strings are escaped, and the layout is the documented one.
#include "core/common/json_writer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <limits>

using rigscope::JsonWriter;

class TestJsonWriter : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void layout();
    void emptyContainers();
    void numbersRoundTrip_data();
    void numbersRoundTrip();
    void nonFiniteIsNull();
    void stringsEscaped_data();
    void stringsEscaped();
    void nestedDocumentParses();
};

namespace {

QJsonDocument parse(const std::string& text)
{
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
    if (error.error != QJsonParseError::NoError)
        qWarning("not JSON (%s at %d): %s", qPrintable(error.errorString()), error.offset, text.c_str());
    return document;
}

} // namespace

void TestJsonWriter::layout()
{
    JsonWriter json;
    json.beginObject();
    json.key("file");
    json.value("a.glb");
    json.key("samples");
    json.beginArray();
    json.beginObject();
    json.key("time");
    json.value(0.5);
    json.key("min");
    json.vector3(1.0, -2.0, 0.25);
    json.endObject();
    json.value(3.0);
    json.endArray();
    json.key("clip");
    json.null();
    json.endObject();
    QCOMPARE(QString::fromStdString(json.text()), QStringLiteral("{\n"
                                                                 "    \"file\": \"a.glb\",\n"
                                                                 "    \"samples\": [\n"
                                                                 "        {\n"
                                                                 "            \"time\": 0.5,\n"
                                                                 "            \"min\": [1, -2, 0.25]\n"
                                                                 "        },\n"
                                                                 "        3\n"
                                                                 "    ],\n"
                                                                 "    \"clip\": null\n"
                                                                 "}\n"));
}

void TestJsonWriter::emptyContainers()
{
    JsonWriter json;
    json.beginObject();
    json.key("a");
    json.beginArray();
    json.endArray();
    json.key("o");
    json.beginObject();
    json.endObject();
    json.endObject();
    QCOMPARE(QString::fromStdString(json.text()), QStringLiteral("{\n    \"a\": [],\n    \"o\": {}\n}\n"));
    const QJsonObject object = parse(json.text()).object();
    QVERIFY(object.value(QStringLiteral("a")).isArray());
    QVERIFY(object.value(QStringLiteral("o")).isObject());
}

void TestJsonWriter::numbersRoundTrip_data()
{
    QTest::addColumn<double>("number");
    QTest::newRow("float widened") << double(0.1f);
    QTest::newRow("negative float") << double(-123.456f);
    QTest::newRow("tiny") << 1e-300;
    QTest::newRow("denormal") << std::numeric_limits<double>::denorm_min();
    QTest::newRow("huge") << 1.7976931348623157e308;
    QTest::newRow("float max") << double(std::numeric_limits<float>::max());
    QTest::newRow("integer") << 65536.0;
    QTest::newRow("negative zero") << -0.0;
    QTest::newRow("third") << 1.0 / 3.0;
}

void TestJsonWriter::numbersRoundTrip()
{
    QFETCH(double, number);
    JsonWriter json;
    json.beginArray();
    json.value(number);
    json.vector3(number, -number, number * 0.5);
    json.endArray();
    const QJsonArray array = parse(json.text()).array();
    QCOMPARE(array.size(), 2);
    QCOMPARE(array[0].toDouble(), number); // exactly: the text is the shortest that reads back the same
    const QJsonArray v = array[1].toArray();
    QCOMPARE(v.size(), 3);
    QCOMPARE(v[0].toDouble(), number);
    QCOMPARE(v[1].toDouble(), -number);
    QCOMPARE(v[2].toDouble(), number * 0.5);
}

void TestJsonWriter::nonFiniteIsNull()
{
    JsonWriter json;
    json.beginArray();
    json.value(std::numeric_limits<double>::infinity());
    json.value(std::nan(""));
    json.vector3(1.0, -std::numeric_limits<double>::infinity(), 2.0);
    json.endArray();
    QCOMPARE(QString::fromStdString(json.text()), QStringLiteral("[\n    null,\n    null,\n    [1, null, 2]\n]\n"));
    QVERIFY(!parse(json.text()).isNull());
}

void TestJsonWriter::stringsEscaped_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::newRow("plain") << QByteArray("Armature|mixamo.com|Layer0");
    QTest::newRow("quote and backslash") << QByteArray("say \"hi\" \\ bye");
    QTest::newRow("controls") << QByteArray("tab\tnew\nline\rbell\x07 esc\x1b end\x1f");
    QTest::newRow("utf-8") << QByteArray("h\xc3\xa9ros \xe8\xa7\x92\xe8\x89\xb2");
    QTest::newRow("empty") << QByteArray();
}

void TestJsonWriter::stringsEscaped()
{
    QFETCH(QByteArray, text);
    JsonWriter json;
    json.beginObject();
    json.key(text.toStdString()); // keys are escaped like values
    json.value(text.toStdString());
    json.endObject();
    QVERIFY2(json.text().find_first_of("\t\r\x07\x1b\x1f") == std::string::npos, json.text().c_str());
    const QJsonObject object = parse(json.text()).object();
    QCOMPARE(object.size(), 1);
    QCOMPARE(object.begin().key(), QString::fromUtf8(text));
    QCOMPARE(object.begin().value().toString(), QString::fromUtf8(text));
}

void TestJsonWriter::nestedDocumentParses()
{
    JsonWriter json;
    json.beginObject();
    json.key("samples");
    json.beginArray();
    for (int i = 0; i < 100; ++i) {
        json.beginObject();
        json.key("time");
        json.value(i / 30.0);
        json.key("aabb");
        json.beginObject();
        json.key("min");
        json.vector3(-i, -2.0 * i, -3.0 * i);
        json.endObject();
        json.endObject();
    }
    json.endArray();
    json.endObject();
    const QJsonArray samples = parse(json.text()).object().value(QStringLiteral("samples")).toArray();
    QCOMPARE(samples.size(), 100);
    for (int i = 0; i < 100; ++i) {
        const QJsonObject sample = samples[i].toObject();
        QCOMPARE(sample.value(QStringLiteral("time")).toDouble(), i / 30.0);
        QCOMPARE(sample.value(QStringLiteral("aabb")).toObject().value(QStringLiteral("min")).toArray()[2].toDouble(),
                 -3.0 * i);
    }
}

QTEST_GUILESS_MAIN(TestJsonWriter)
#include "test_json_writer.moc"
