// Golden screenshots of the bundled sample, rendered by the viewport alone at a fixed 640x480 (the whole
// window depends on fonts, styles and dock sizes; the viewport is only GL): as opened, a bone selected
// (the left forearm, framed with F, with its weight heat map; the sample's IK targets and poles dimmed), and the Wave
// clip posed at 1 s with the bounds shown. The legend is off here (its text depends on the system's fonts;
// test_ui_viewport_views tests it).
//
// Each is compared with tests/ui/golden/NAME.png with a tolerance: a pixel differs when one of its channels
// differs by more than kChannelTolerance, and at most kMaxDifferingFraction of the pixels may differ (Mesa
// versions rasterise edges slightly differently). On a mismatch the rendering is written to
// NAME.actual.png in the build's test folder and its path printed.
//
// Regenerate the goldens (after a deliberate change of the drawing), from the build folder's parent:
//   RIGSCOPE_UPDATE_GOLDEN=1 xvfb-run -a ctest --test-dir build -R test_ui_golden_screenshots
// which writes tests/ui/golden/NAME.png in the source tree (commit them after looking at them).

#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/viewport/viewport_widget.h"

#include <QDir>
#include <QImage>
#include <QTest>

#include <algorithm>
#include <cstdlib>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

constexpr int kChannelTolerance = 24;          // of 255
constexpr double kMaxDifferingFraction = 0.01; // of the pixels

struct Comparison {
    int differing = 0;
    double fraction = 1.0;
    bool sameSize = false;
};

Comparison compare(const QImage& actual, const QImage& golden)
{
    Comparison result;
    result.sameSize = actual.size() == golden.size();
    if (!result.sameSize)
        return result;
    const QImage a = actual.convertToFormat(QImage::Format_RGB32);
    const QImage g = golden.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < a.height(); ++y) {
        const auto* ra = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* rg = reinterpret_cast<const QRgb*>(g.constScanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            const int d = std::max({std::abs(qRed(ra[x]) - qRed(rg[x])), std::abs(qGreen(ra[x]) - qGreen(rg[x])),
                                    std::abs(qBlue(ra[x]) - qBlue(rg[x]))});
            result.differing += d > kChannelTolerance;
        }
    }
    result.fraction = double(result.differing) / double(a.width() * a.height());
    return result;
}

QString goldenPath(const QString& name)
{
    return QStringLiteral(RIGSCOPE_SOURCE_DIR "/tests/ui/golden/%1.png").arg(name);
}

QString actualPath(const QString& name)
{
    return QStringLiteral(RIGSCOPE_UI_TEST_OUTPUT "/%1.actual.png").arg(name);
}

} // namespace

class TestGoldenScreenshots : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void cleanupTestCase();
    void matchesTheGolden_data();
    void matchesTheGolden();
    void comparisonCanFail();

private:
    QImage render(const QString& state);

    CharacterDocument* m_document = nullptr;
    AnimationController* m_animation = nullptr;
    ViewportWidget* m_viewport = nullptr;
};

void TestGoldenScreenshots::initTestCase()
{
    m_document = new CharacterDocument(this);
    m_animation = new AnimationController(*m_document, this);
    m_viewport = new ViewportWidget(*m_document, *m_animation);
    connect(m_animation, &AnimationController::poseRebuilt, m_viewport, &ViewportWidget::replaceCharacter);
    connect(m_animation, &AnimationController::poseChanged, m_viewport, &ViewportWidget::showNewFrame);
    m_viewport->setLegendVisible(false);
    m_viewport->setFixedSize(640, 480);
    m_viewport->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_viewport));
    QVERIFY2(m_document->load(QStringLiteral(RIGSCOPE_SAMPLE)).ok(), RIGSCOPE_SAMPLE);
    QVERIFY(m_animation->waitForFrame());
    QVERIFY2(m_viewport->isGlReady(), qPrintable(m_viewport->glError()));
}

void TestGoldenScreenshots::cleanupTestCase()
{
    delete m_viewport;
}

QImage TestGoldenScreenshots::render(const QString& state)
{
    m_document->setSelectedJoint(-1);
    m_animation->setClip(-1);
    if (state == QLatin1String("selected")) {
        for (int joint = 0; joint < m_document->jointCount(); ++joint)
            if (m_document->jointName(joint) == QLatin1String("Arm_Low_Lf"))
                m_document->setSelectedJoint(joint);
    } else if (state == QLatin1String("posed")) {
        const auto& clips = m_document->character().clips;
        const auto wave = std::find_if(clips.begin(), clips.end(), [](const Clip& c) { return c.name == "Wave"; });
        if (wave == clips.end())
            return {};
        m_animation->setClip(int(wave - clips.begin()));
        m_animation->setTime(1.0f);
        m_viewport->setBoundsVisible(true);
    }
    if (!m_animation->waitForFrame())
        return {};
    // The same camera for every pose (the character's framing, F for the selection); the view angle is the
    // default one, set again because frameAll keeps the current direction.
    m_viewport->setViewAngle(OrbitCamera::ViewAngle::ThreeQuarter);
    if (state == QLatin1String("selected"))
        m_viewport->frameSelection();
    else
        m_viewport->frameAll();
    return m_viewport->grabFramebuffer();
}

void TestGoldenScreenshots::matchesTheGolden_data()
{
    QTest::addColumn<QString>("state");
    QTest::newRow("opened") << QStringLiteral("opened");
    QTest::newRow("selected") << QStringLiteral("selected");
    QTest::newRow("posed") << QStringLiteral("posed");
}

void TestGoldenScreenshots::matchesTheGolden()
{
    QFETCH(QString, state);
    const QString name = QStringLiteral("sample_") + state;
    const QImage actual = render(state);
    QVERIFY(!actual.isNull());
    QCOMPARE(actual.size(), QSize(640, 480));
    if (qEnvironmentVariableIntValue("RIGSCOPE_UPDATE_GOLDEN") == 1) {
        QVERIFY(QDir().mkpath(QFileInfo(goldenPath(name)).absolutePath()));
        QVERIFY(actual.save(goldenPath(name)));
        qInfo("wrote %s", qPrintable(goldenPath(name)));
        return;
    }
    const QImage golden(goldenPath(name));
    QVERIFY2(!golden.isNull(),
             qPrintable(goldenPath(name) + QStringLiteral(" is missing (RIGSCOPE_UPDATE_GOLDEN=1 writes it)")));
    const Comparison result = compare(actual, golden);
    qInfo("%s: %d of %d pixels differ by more than %d", qPrintable(name), result.differing,
          actual.width() * actual.height(), kChannelTolerance);
    if (!result.sameSize || result.fraction > kMaxDifferingFraction) {
        actual.save(actualPath(name));
        qWarning("%s: the rendering differs from the golden; it is in %s", qPrintable(name),
                 qPrintable(actualPath(name)));
    }
    QVERIFY(result.sameSize);
    QVERIFY2(result.fraction <= kMaxDifferingFraction,
             qPrintable(QStringLiteral("%1 pixels (%2 %) differ by more than %3")
                            .arg(result.differing)
                            .arg(result.fraction * 100.0, 0, 'f', 3)
                            .arg(kChannelTolerance)));
}

void TestGoldenScreenshots::comparisonCanFail()
{
    // The three states differ from each other far beyond the tolerance: the comparison is not blind.
    const QImage opened = render(QStringLiteral("opened"));
    const QImage selected = render(QStringLiteral("selected"));
    const QImage posed = render(QStringLiteral("posed"));
    QVERIFY(compare(selected, opened).fraction > kMaxDifferingFraction);
    QVERIFY(compare(posed, opened).fraction > kMaxDifferingFraction);
    QCOMPARE(compare(opened, opened).differing, 0);
    QVERIFY(!compare(opened, opened.scaled(320, 240)).sameSize);
}

QTEST_MAIN(TestGoldenScreenshots)
#include "test_golden_screenshots.moc"
