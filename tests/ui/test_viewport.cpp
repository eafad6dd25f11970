// The viewport under a real GL context (xvfb + Mesa): the main window opens a character, renders one
// frame, and the frame shows it (not one flat colour; the centre differs from the background). The
// frames are saved beside the test binary's build folder for inspection.

#include "tests/support/test_support.h"
#include "tests/ui/fake_user_interaction.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"
#include "ui/panels/bounds_panel.h"
#include "ui/viewport/viewport_widget.h"

#include "core/animation/pose.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QImage>
#include <QSet>
#include <QSurfaceFormat>
#include <QtTest>

using namespace rigscope;
using namespace rigscope::ui;

namespace {

struct FrameCheck {
    int distinctColours = 0;
    double centreDiffering = 0.0; // fraction of the centre region's pixels unlike the background
};

FrameCheck inspect(const QImage& image)
{
    FrameCheck check;
    const QRgb background = image.pixel(2, 2);
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    check.distinctColours = int(colours.size());
    const QRect centre(image.width() * 2 / 5, image.height() * 2 / 5, image.width() / 5, image.height() / 5);
    int differing = 0;
    int total = 0;
    for (int y = centre.top(); y <= centre.bottom(); ++y)
        for (int x = centre.left(); x <= centre.right(); ++x) {
            const QRgb p = image.pixel(x, y);
            const int d = std::abs(qRed(p) - qRed(background)) + std::abs(qGreen(p) - qGreen(background)) +
                          std::abs(qBlue(p) - qBlue(background));
            differing += d > 24;
            ++total;
        }
    check.centreDiffering = double(differing) / double(total);
    return check;
}

int differingPixels(const QImage& a, const QImage& b)
{
    int count = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y)
        for (int x = 0; x < std::min(a.width(), b.width()); ++x)
            count += a.pixel(x, y) != b.pixel(x, y);
    return count;
}

void save(const QImage& image, const QString& name)
{
    const QString path = QDir(QStringLiteral(RIGSCOPE_UI_TEST_OUTPUT)).filePath(name);
    if (!image.save(path))
        qWarning("could not save %s", qPrintable(path));
    else
        qInfo("frame saved to %s", qPrintable(path));
}

} // namespace

class TestViewport : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void rendersTheTestRig();
    void rendersTheSample();
    void showsTheNumbersOfTheCli();
    void explainsAWrongBindBox();
    void survivesReparenting();
    void screenSizeAndLodFollowTheCamera();
    void clickSelectsTheJointUnderTheCursor();

private:
    QImage renderFrame(MainWindow& window);
};

void TestViewport::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("RigScopeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("test_ui_viewport"));
}

QImage TestViewport::renderFrame(MainWindow& window)
{
    window.resize(1100, 760);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window) || !window.animation().waitForFrame())
        return {};
    return window.viewport()->grabFramebuffer();
}

void TestViewport::rendersTheTestRig()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    const QImage rest = renderFrame(window);
    QVERIFY2(window.viewport()->isGlReady(), qPrintable(window.viewport()->glError()));
    QVERIFY(!rest.isNull());
    save(rest, QStringLiteral("viewport_test_rig.png"));
    const FrameCheck check = inspect(rest);
    QVERIFY2(check.distinctColours > 8, qPrintable(QString::number(check.distinctColours)));
    QVERIFY2(check.centreDiffering > 0.2, qPrintable(QString::number(check.centreDiffering)));

    // Selecting a joint tints its skin and highlights it: the frame changes.
    window.document().setSelectedJoint(2);
    const QImage selected = window.viewport()->grabFramebuffer();
    save(selected, QStringLiteral("viewport_test_rig_selected.png"));
    QVERIFY(differingPixels(rest, selected) > 200);

    // Posing the clip moves the mesh and the live bounds.
    window.document().setSelectedJoint(-1);
    window.animation().setClip(0);
    window.animation().setTime(1.0f);
    QVERIFY(window.animation().waitForFrame());
    const QImage posed = window.viewport()->grabFramebuffer();
    save(posed, QStringLiteral("viewport_test_rig_posed.png"));
    QVERIFY(differingPixels(rest, posed) > 200);
}

void TestViewport::rendersTheSample()
{
    const QString sample = test::samplePath();
    if (!QFileInfo::exists(sample))
        QFAIL("the bundled sample is missing");
    auto fake = std::make_unique<test::FakeUserInteraction>();
    test::FakeUserInteraction* asked = fake.get();
    MainWindow window(std::move(fake));
    QVERIFY(window.openFileAndWait(sample));
    QVERIFY(asked->errors.isEmpty());
    const QImage frame = renderFrame(window);
    QVERIFY2(window.viewport()->isGlReady(), qPrintable(window.viewport()->glError()));
    save(frame, QStringLiteral("viewport_sample.png"));
    const FrameCheck check = inspect(frame);
    QVERIFY2(check.distinctColours > 32, qPrintable(QString::number(check.distinctColours)));
    QVERIFY2(check.centreDiffering > 0.2, qPrintable(QString::number(check.centreDiffering)));
    if (!window.document().character().clips.empty()) {
        window.animation().setClip(0);
        window.animation().setTime(window.animation().duration() * 0.5f);
        QVERIFY(window.animation().waitForFrame());
        save(window.viewport()->grabFramebuffer(), QStringLiteral("viewport_sample_posed.png"));
    }
    // The whole window (panels included), with a joint selected, for a look at the layout.
    window.document().setSelectedJoint(window.document().jointCount() / 3);
    save(window.grab().toImage(), QStringLiteral("window_sample.png"));
}

void TestViewport::showsTheNumbersOfTheCli()
{
    // The bounds the GUI shows for a clip and time are those `rigscope-cli bounds` prints for them: one
    // evaluator in core serves both.
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    QVERIFY(window.openFileAndWait(test::samplePath()));
    QVERIFY(!renderFrame(window).isNull());
    window.animation().setClip(1);
    window.animation().setTime(1.25f);
    QVERIFY(window.animation().waitForFrame());
    const FrameBounds shown = window.animation().frame()->frame.bounds;
    QCOMPARE(window.animation().frame()->time, 1.25f);
    const test::CliRun run =
        test::runCli({QStringLiteral("bounds"), test::samplePath(), QStringLiteral("--clip"), QStringLiteral("1"),
                      QStringLiteral("--time"), QStringLiteral("1.25"), QStringLiteral("--json")});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject sample =
        QJsonDocument::fromJson(run.out).object()[QStringLiteral("samples")].toArray().first().toObject();
    const auto vec = [](const QJsonValue& v) {
        const QJsonArray a = v.toArray();
        return glm::vec3(float(a[0].toDouble()), float(a[1].toDouble()), float(a[2].toDouble()));
    };
    const QJsonObject aabb = sample[QStringLiteral("aabb")].toObject();
    QCOMPARE(shown.box.min, vec(aabb[QStringLiteral("min")]));
    QCOMPARE(shown.box.max, vec(aabb[QStringLiteral("max")]));
    const float radius = float(sample[QStringLiteral("sphere")][QStringLiteral("radius")].toDouble());
    QVERIFY(std::abs(shown.sphere.radius - radius) <= 1e-6f * radius);
    QCOMPARE(shown.outsideBindPose, float(sample[QStringLiteral("outsideBindPose")].toDouble()));
    // The sample's bind box holds its rest pose: no finding.
    QVERIFY2(window.boundsPanel()->bindFinding().isEmpty(), qPrintable(window.boundsPanel()->bindFinding()));
    // And the panel prints that radius.
    window.boundsPanel()->refresh();
    QVERIFY2(window.boundsPanel()->summary().contains(QString::number(double(radius), 'f', 3)),
             qPrintable(window.boundsPanel()->summary()));
}

void TestViewport::explainsAWrongBindBox()
{
    RIGSCOPE_REQUIRE_ASSET(soldier, "Soldier.glb");
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    QVERIFY(window.openFileAndWait(soldier));
    QVERIFY(!renderFrame(window).isNull());
    window.boundsPanel()->refresh();
    // Mixamo's armature scale: the bind box is 100 times too small, and the panel says so in words.
    const QString finding = window.boundsPanel()->bindFinding();
    QVERIFY2(finding.contains(QStringLiteral("too small")) && finding.contains(QStringLiteral("scale")),
             qPrintable(finding));
}

void TestViewport::survivesReparenting()
{
    // Re-parenting a QOpenGLWidget's top level recreates its context: resources must be released and
    // created again without errors, and the next frame still shows the character.
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    const QImage before = renderFrame(window);
    QVERIFY(!before.isNull());
    ViewportWidget* viewport = window.viewport();
    QWidget holder;
    holder.resize(800, 600);
    viewport->setParent(&holder);
    viewport->resize(800, 600);
    holder.show();
    QVERIFY(QTest::qWaitForWindowExposed(&holder));
    const QImage after = viewport->grabFramebuffer();
    QVERIFY2(viewport->isGlReady(), qPrintable(viewport->glError()));
    QVERIFY(inspect(after).centreDiffering > 0.2);
    window.setCentralWidget(viewport); // back home: the window's panels refer to it
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(inspect(viewport->grabFramebuffer()).centreDiffering > 0.2);
}

void TestViewport::screenSizeAndLodFollowTheCamera()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    QVERIFY(!renderFrame(window).isNull());
    BoundsPanel* bounds = window.boundsPanel();
    ViewportWidget* viewport = window.viewport();
    viewport->frameAll();
    const double framed = bounds->screenSize().areaPixels;
    QVERIFY2(framed > 1000.0, qPrintable(QString::number(framed)));
    QVERIFY(bounds->lod().ticking);
    QVERIFY(bounds->summary().contains(QStringLiteral("ticked")));
    // Far away the character covers a few pixels: the animation is no longer ticked.
    viewport->camera().zoom(-40.0f);
    Q_EMIT viewport->cameraChanged();
    QVERIFY(bounds->screenSize().areaPixels < 32.0);
    QVERIFY(!bounds->lod().ticking);
    QVERIFY(bounds->summary().contains(QStringLiteral("NOT ticked")));
    // Back close: ticked again (past the hysteresis band).
    viewport->frameAll();
    QVERIFY(bounds->lod().ticking);
}

void TestViewport::clickSelectsTheJointUnderTheCursor()
{
    MainWindow window(std::make_unique<test::FakeUserInteraction>());
    window.document().setCharacter(test::makeUiTestRig(), QStringLiteral("rig.glb"));
    renderFrame(window);
    ViewportWidget* viewport = window.viewport();

    // Where each joint is drawn, from the rest pose (the window shows it before any clip is chosen).
    const Character& character = window.document().character();
    const PoseEvaluator evaluator(character);
    std::vector<Transform> local(evaluator.nodeCount());
    std::vector<glm::mat4> world(evaluator.nodeCount());
    evaluator.restPose(local);
    evaluator.computeWorldMatrices(local, world);
    const glm::mat4 viewProjection = viewport->projectionMatrix() * viewport->viewMatrix();
    const std::vector<int>& joints = window.document().mappedSkin()->joints;
    std::vector<QPoint> pixels;
    for (int node : joints) {
        const glm::vec4 clip = viewProjection * glm::vec4(glm::vec3(world[std::size_t(node)][3]), 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        pixels.emplace_back(qRound((ndc.x * 0.5f + 0.5f) * float(viewport->width())),
                            qRound((0.5f - ndc.y * 0.5f) * float(viewport->height())));
    }
    // A joint drawn well apart from every other one, so the expected answer is unambiguous.
    int target = -1;
    for (std::size_t j = 0; j < pixels.size() && target < 0; ++j) {
        bool apart = viewport->rect().contains(pixels[j]);
        for (std::size_t k = 0; k < pixels.size() && apart; ++k)
            apart = k == j || (pixels[j] - pixels[k]).manhattanLength() > 40;
        if (apart)
            target = int(j);
    }
    QVERIFY2(target >= 0, "the test rig has no joint drawn apart from the others");

    QTest::mouseClick(viewport, Qt::LeftButton, {}, pixels[std::size_t(target)] + QPoint(2, -1));
    QCOMPARE(window.document().selectedJoint(), target);

    // A drag orbits and keeps the selection; a click on empty space clears it.
    const QPoint start = pixels[std::size_t(target)];
    QTest::mousePress(viewport, Qt::LeftButton, {}, start);
    QMouseEvent move(QEvent::MouseMove, QPointF(start + QPoint(60, 0)),
                     viewport->mapToGlobal(QPointF(start + QPoint(60, 0))), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QCoreApplication::sendEvent(viewport, &move);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, start + QPoint(60, 0));
    QCOMPARE(window.document().selectedJoint(), target);
    QTest::mouseClick(viewport, Qt::LeftButton, {}, QPoint(1, 1));
    QCOMPARE(window.document().selectedJoint(), -1);
}

QTEST_MAIN(TestViewport)
#include "test_viewport.moc"
