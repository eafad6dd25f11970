// The frame evaluator reproduces the bounds RigScope computed before it (golden/*.json, written by
// `rigscope-cli bounds FILE --clip C --samples N --json` of the previous evaluator) to 1e-6 of the size:
// per sample box, sphere and fraction outside the bind box, the clip bounds and the bind-pose bounds, on
// the sample character and, when present, the shared real characters.

#include "core/evaluation/clip_bounds.h"
#include "core/io/character_import.h"
#include "tests/support/test_support.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace rigscope;

namespace {

glm::vec3 vec(const QJsonValue& value)
{
    const QJsonArray a = value.toArray();
    return glm::vec3(float(a[0].toDouble()), float(a[1].toDouble()), float(a[2].toDouble()));
}

// Compares a box and sphere with the golden object {aabb: {min, max}, sphere: {center, radius}}.
QString compare(const QJsonObject& golden, const Aabb& box, const Sphere& sphere, float tolerance)
{
    const QJsonObject aabb = golden[QStringLiteral("aabb")].toObject();
    const QJsonObject s = golden[QStringLiteral("sphere")].toObject();
    const float errors[] = {glm::length(box.min - vec(aabb[QStringLiteral("min")])),
                            glm::length(box.max - vec(aabb[QStringLiteral("max")])),
                            glm::length(sphere.center - vec(s[QStringLiteral("center")])),
                            std::abs(sphere.radius - float(s[QStringLiteral("radius")].toDouble()))};
    for (float e : errors)
        if (!(e <= tolerance))
            return QStringLiteral("differs by %1 (tolerance %2)").arg(double(e)).arg(double(tolerance));
    return {};
}

} // namespace

class TestEvaluationGolden : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void reproducesPreviousBounds_data()
    {
        QTest::addColumn<QString>("golden");
        QTest::addColumn<QString>("character");
        const QString dir = QStringLiteral(RIGSCOPE_SOURCE_DIR "/tests/core/evaluation/golden/");
        for (const QString& name : QDir(dir).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
            const QString stem = name.section(QLatin1Char('_'), 0, 0);
            const QString character =
                stem == QLatin1String("sample") ? test::samplePath() : test::assetPath(stem + QStringLiteral(".glb"));
            QTest::newRow(qPrintable(name)) << dir + name << character;
        }
    }
    void reproducesPreviousBounds()
    {
        QFETCH(QString, golden);
        QFETCH(QString, character);
        if (character.isEmpty())
            QSKIP("the shared real characters are not present (../shared/assets or RIGSCOPE_TEST_ASSETS)");
        QFile file(golden);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
        QVERIFY(!root.isEmpty());
        const Result<Character> loaded = loadCharacter(character.toStdString());
        QVERIFY(loaded.ok());
        const Clip* clip = nullptr;
        for (const Clip& c : loaded->clips)
            if (!root[QStringLiteral("clip")].isNull() &&
                QString::fromStdString(c.name) == root[QStringLiteral("clip")].toString())
                clip = &c;
        QCOMPARE(clip == nullptr, root[QStringLiteral("clip")].isNull());
        std::vector<float> times;
        const QJsonArray samples = root[QStringLiteral("samples")].toArray();
        for (const QJsonValue& sample : samples)
            times.push_back(float(sample[QStringLiteral("time")].toDouble()));

        const CharacterEvaluation evaluation(*loaded);
        const ClipBounds bounds = computeClipBounds(evaluation, {}, clip, times);
        const QJsonObject clipGolden = root[QStringLiteral("clipBounds")].toObject();
        const glm::vec3 size = vec(clipGolden[QStringLiteral("aabb")][QStringLiteral("max")]) -
                               vec(clipGolden[QStringLiteral("aabb")][QStringLiteral("min")]);
        const float tolerance = 1e-6f * std::max({size.x, size.y, size.z});
        for (qsizetype i = 0; i < samples.size(); ++i) {
            const QJsonObject sample = samples[i].toObject();
            const FrameBounds& frame = bounds.frames[std::size_t(i)];
            const QString why = compare(sample, frame.box, frame.sphere, tolerance);
            QVERIFY2(why.isEmpty(), qPrintable(QStringLiteral("sample %1: %2").arg(i).arg(why)));
            QVERIFY(std::abs(frame.outsideBindPose - float(sample[QStringLiteral("outsideBindPose")].toDouble())) <=
                    1e-6f);
        }
        QString why = compare(clipGolden, bounds.box, bounds.sphere, tolerance);
        QVERIFY2(why.isEmpty(), qPrintable(QStringLiteral("clip bounds: ") + why));
        const QJsonObject bind = root[QStringLiteral("bindPose")].toObject();
        const glm::vec3 bindSize = vec(bind[QStringLiteral("aabb")][QStringLiteral("max")]) -
                                   vec(bind[QStringLiteral("aabb")][QStringLiteral("min")]);
        why = compare(bind, evaluation.bindPose().box, evaluation.bindPose().sphere,
                      1e-6f * std::max({bindSize.x, bindSize.y, bindSize.z}));
        QVERIFY2(why.isEmpty(), qPrintable(QStringLiteral("bind pose: ") + why));
    }
};

QTEST_GUILESS_MAIN(TestEvaluationGolden)
#include "test_evaluation_golden.moc"
