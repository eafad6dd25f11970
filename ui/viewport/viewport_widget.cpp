#include "ui/viewport/viewport_widget.h"

#include "core/evaluation/helper_joints.h"
#include "core/evaluation/viewing.h"
#include "core/picking/joint_picking.h"

#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/viewport/shaders.h"

#include <QElapsedTimer>
#include <QScopeGuard>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QImage>
#include <QOpenGLPaintDevice>
#include <QOpenGLShaderProgram>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace rigscope::ui {

namespace {

constexpr glm::vec3 kBackground{0.15f, 0.16f, 0.18f};
constexpr glm::vec3 kGridColor{0.26f, 0.27f, 0.30f};
constexpr glm::vec3 kGridMajorColor{0.36f, 0.37f, 0.41f};

QSurfaceFormat viewportFormat()
{
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    return format;
}

// A "nice" grid cell (1, 2 or 5 times a power of ten) about a tenth of the character's size.
float gridCellSize(float extent)
{
    const float raw = std::max(extent, 1e-3f) / 10.0f;
    const float power = std::pow(10.0f, std::floor(std::log10(raw)));
    for (float nice : {1.0f, 2.0f, 5.0f})
        if (raw <= nice * power)
            return nice * power;
    return 10.0f * power;
}

QColor toColor(const glm::vec3& c)
{
    return QColor::fromRgbF(c.r, c.g, c.b);
}

} // namespace

ViewportWidget::ViewportWidget(CharacterDocument& document, const AnimationController& animation, QWidget* parent)
    : QOpenGLWidget(parent), m_document(document), m_animation(animation)
{
    setFormat(viewportFormat());
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    m_clockSinceStart.start();
    connect(&m_document, &CharacterDocument::selectedJointChanged, this, [this] {
        m_tintDirty = true;
        update();
    });
}

ViewportWidget::~ViewportWidget()
{
    // ~QOpenGLWidget destroys the context after this body: its aboutToBeDestroyed must not call releaseGl()
    // on the members destroyed by then (UBSan: member call on a QOpenGLWidget).
    disconnect(m_contextGoing);
    // The context may already be gone (aboutToBeDestroyed released everything) or never have existed.
    if (m_glReady && context()) {
        makeCurrent();
        releaseGl();
        doneCurrent();
    }
}

glm::mat4 ViewportWidget::projectionMatrix() const
{
    return m_camera.projectionMatrix(float(width()) / float(std::max(height(), 1)));
}

void ViewportWidget::setBoundsVisible(bool visible)
{
    if (visible == m_boundsVisible)
        return;
    m_boundsVisible = visible;
    update();
    Q_EMIT boundsVisibleChanged(visible); // the View menu and the Bounds panel both follow it
}

void ViewportWidget::setSkeletonVisible(bool visible)
{
    m_skeletonVisible = visible;
    update();
}

void ViewportWidget::setHelperBonesVisible(bool visible)
{
    m_helpersVisible = visible;
    update();
}

void ViewportWidget::setLegendVisible(bool visible)
{
    m_legendVisible = visible;
    update();
}

void ViewportWidget::setOrthographic(bool orthographic)
{
    m_camera.setProjection(orthographic ? OrbitCamera::Projection::Orthographic : OrbitCamera::Projection::Perspective);
    Q_EMIT cameraChanged();
    update();
}

void ViewportWidget::setViewAngle(OrbitCamera::ViewAngle angle)
{
    m_camera.setViewAngle(angle);
    Q_EMIT cameraChanged();
    update();
}

int ViewportWidget::framesPaintedInLastSecond() const
{
    return m_frameRate.framesInLastSecond(m_clockSinceStart.elapsed());
}

void ViewportWidget::frameSelection()
{
    const EvaluatedFrame* frame = m_animation.frame();
    const int node = m_document.nodeOfJoint(m_document.selectedJoint());
    if (!frame || node < 0) {
        frameAll();
        return;
    }
    const Aabb box = jointFramingBox(frame->character->evaluation, frame->frame, node);
    if (box.isEmpty() || !isFinite(box)) {
        frameAll();
        return;
    }
    m_camera.frame(box);
    Q_EMIT cameraChanged();
    update();
}

LegendContent ViewportWidget::legendContent() const
{
    LegendContent content;
    const EvaluatedFrame* frame = m_animation.frame();
    if (!frame)
        return content;
    const bool selected = m_document.selectedJoint() >= 0;
    if (m_skeletonVisible) {
        content.entries.push_back({tr("Skeleton"), toColor(kBoneColor)});
        const bool anyHelper =
            std::find(m_helperJoints.begin(), m_helperJoints.end(), std::uint8_t(1)) != m_helperJoints.end();
        if (anyHelper && m_helpersVisible)
            content.entries.push_back({tr("Helper bone (IK target, pole)"), toColor(kHelperBoneColor)});
        if (selected)
            content.entries.push_back({tr("Selected bone"), toColor(kSelectedColor)});
    }
    const FrameBounds& bounds = frame->frame.bounds;
    if (m_boundsVisible && bounds.finite) {
        content.entries.push_back({tr("Bind-pose box"), toColor(kBindBoundsColor)});
        if (!frame->character->evaluation.bindPose().sphere.isEmpty())
            content.entries.push_back({tr("Bind-pose sphere"), toColor(kBindBoundsColor * 0.8f)});
        content.entries.push_back({tr("Live box (this frame)"), toColor(kLiveBoundsColor)});
        if (!bounds.sphere.isEmpty())
            content.entries.push_back({tr("Live exact sphere"), toColor(kLiveBoundsColor * 0.8f)});
        if (bounds.character.box.min != bounds.box.min || bounds.character.box.max != bounds.box.max)
            content.entries.push_back({tr("Whole character box"), toColor(kCharacterBoundsColor)});
    }
    if (selected) {
        content.heatRamp = true;
        content.rampFrom = toColor(kBaseColor);
        content.rampTo = toColor(kTintColor);
    }
    return content;
}

void ViewportWidget::frameAll()
{
    const EvaluatedFrame* frame = m_animation.frame();
    if (!frame) {
        m_frameOnNextFrame = true; // the character's first frame is still being evaluated
        return;
    }
    m_camera.frame(framingBox(frame->character->evaluation, frame->frame));
    Q_EMIT cameraChanged();
    update();
}

void ViewportWidget::showNewFrame()
{
    if (m_frameOnNextFrame && m_animation.frame()) {
        m_frameOnNextFrame = false;
        rebuildGrid();
        frameAll();
    }
    update();
}

void ViewportWidget::replaceCharacter()
{
    m_meshesDirty = true;
    m_tintDirty = true;
    m_frameOnNextFrame = true;
    m_grid.clear();
    update();
}

void ViewportWidget::initializeGL()
{
    initializeOpenGLFunctions();
    disconnect(m_contextGoing); // a new context after re-parenting; the old one is gone
    m_contextGoing = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGl();
        doneCurrent();
    });
    const QSurfaceFormat actual = context()->format();
    if (actual.majorVersion() * 10 + actual.minorVersion() < 33) {
        m_glError =
            tr("OpenGL 3.3 is required; this context is %1.%2").arg(actual.majorVersion()).arg(actual.minorVersion());
        return;
    }
    m_meshProgram = std::make_unique<QOpenGLShaderProgram>();
    m_lineProgram = std::make_unique<QOpenGLShaderProgram>();
    const bool built = m_meshProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kMeshVertex) &&
                       m_meshProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kMeshFragment) &&
                       m_meshProgram->link() &&
                       m_lineProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kLineVertex) &&
                       m_lineProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kLineFragment) &&
                       m_lineProgram->link();
    if (!built) {
        m_glError = tr("shader build failed: %1 %2").arg(m_meshProgram->log(), m_lineProgram->log());
        m_meshProgram.reset();
        m_lineProgram.reset();
        return;
    }
    glGenVertexArrays(1, &m_lineVao);
    glGenBuffers(1, &m_lineVbo);
    glBindVertexArray(m_lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, m_lineVbo);
    const GLsizei stride = LineBatch::kFloatsPerVertex * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    m_glReady = true;
    m_meshesDirty = true;
    m_tintDirty = true;
}

void ViewportWidget::releaseGl()
{
    if (!m_glReady)
        return;
    releaseMeshBuffers();
    glDeleteBuffers(1, &m_lineVbo);
    glDeleteVertexArrays(1, &m_lineVao);
    m_lineVbo = m_lineVao = 0;
    m_meshProgram.reset();
    m_lineProgram.reset();
    m_glReady = false;
    // A new context (after re-parenting) gets everything uploaded again.
    m_meshesDirty = true;
    m_uploadedFrame = nullptr;
}

void ViewportWidget::releaseMeshBuffers()
{
    for (GpuMesh& mesh : m_gpuMeshes) {
        const unsigned buffers[] = {mesh.positions, mesh.normals, mesh.tint, mesh.indices};
        glDeleteBuffers(4, buffers);
        glDeleteVertexArrays(1, &mesh.vao);
    }
    m_gpuMeshes.clear();
}

ViewportWidget::GpuMesh ViewportWidget::createGpuMesh(const float* positions, const float* normals,
                                                      std::size_t vertexCount, const std::uint32_t* indices,
                                                      std::size_t indexCount, bool dynamic)
{
    GpuMesh gpu;
    const GLenum usage = dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW;
    const auto vertexBytes = GLsizeiptr(vertexCount * 3 * sizeof(float));
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    unsigned buffers[4];
    glGenBuffers(4, buffers);
    gpu.positions = buffers[0];
    gpu.normals = buffers[1];
    gpu.tint = buffers[2];
    gpu.indices = buffers[3];
    glBindBuffer(GL_ARRAY_BUFFER, gpu.positions);
    glBufferData(GL_ARRAY_BUFFER, vertexBytes, positions, usage);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    gpu.hasNormals = normals != nullptr;
    glBindBuffer(GL_ARRAY_BUFFER, gpu.normals);
    glBufferData(GL_ARRAY_BUFFER, gpu.hasNormals ? vertexBytes : 0, normals, usage);
    if (gpu.hasNormals) {
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    } else {
        glDisableVertexAttribArray(1);
    }
    glBindBuffer(GL_ARRAY_BUFFER, gpu.tint);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertexCount * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indexCount * sizeof(std::uint32_t)), indices, GL_STATIC_DRAW);
    gpu.indexCount = static_cast<int>(indexCount);
    gpu.vertexCount = static_cast<int>(vertexCount);
    glBindVertexArray(0);
    return gpu;
}

void ViewportWidget::createMeshBuffers()
{
    releaseMeshBuffers();
    m_meshesDirty = false;
    m_tintDirty = true;
    m_uploadedFrame = nullptr;
    const CharacterEvaluation* evaluation = m_animation.evaluation();
    if (!evaluation)
        return;
    // Skinned meshes first (index i matches skinnedMeshes()[i]); their positions come with every frame.
    for (const SkinnedMeshData& mesh : evaluation->skinnedMeshes()) {
        m_gpuMeshes.push_back(
            createGpuMesh(nullptr, nullptr, mesh.vertexCount(), mesh.indices.data(), mesh.indices.size(), true));
        if (!mesh.normals.empty()) {
            GpuMesh& gpu = m_gpuMeshes.back();
            gpu.hasNormals = true;
            glBindBuffer(GL_ARRAY_BUFFER, gpu.normals);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.normals.size() * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
            glBindVertexArray(gpu.vao);
            glEnableVertexAttribArray(1);
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
            glBindVertexArray(0);
        }
    }
    // Unskinned primitives (props, robot parts parented to bones) are placed by their node's world matrix.
    for (std::size_t r = 0; r < evaluation->rigidMeshes().size(); ++r) {
        const RigidMeshData& rigid = evaluation->rigidMeshes()[r];
        GpuMesh gpu = createGpuMesh(rigid.positions.data(), rigid.normals.empty() ? nullptr : rigid.normals.data(),
                                    rigid.vertexCount(), rigid.indices.data(), rigid.indices.size(), false);
        gpu.rigid = int(r);
        m_gpuMeshes.push_back(gpu);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void ViewportWidget::rebuildGrid()
{
    // The grid sits under the character's feet in the pose it was loaded in.
    m_grid.clear();
    const EvaluatedFrame* frame = m_animation.frame();
    const Aabb box = frame ? framingBox(frame->character->evaluation, frame->frame) : Aabb{};
    const float extent = box.isEmpty() ? 2.0f : std::max({box.size().x, box.size().y, box.size().z});
    const glm::vec3 center = box.isEmpty() ? glm::vec3(0.0f) : box.center();
    const float floor = box.isEmpty() ? 0.0f : box.min.y;
    const float cell = gridCellSize(extent);
    m_grid.addGrid(std::round(center.x / cell) * cell, std::round(center.z / cell) * cell, floor, cell, 10, kGridColor,
                   kGridMajorColor);
}

void ViewportWidget::uploadPose(const EvaluatedFrame& frame)
{
    const std::size_t skinned = frame.character->evaluation.skinnedMeshes().size();
    for (std::size_t i = 0; i < m_gpuMeshes.size() && i < skinned; ++i) {
        const GpuMesh& gpu = m_gpuMeshes[i];
        const std::span<const float> positions = frame.frame.skinnedPositions(i);
        glBindBuffer(GL_ARRAY_BUFFER, gpu.positions);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(positions.size_bytes()), positions.data());
        const std::span<const float> normals = frame.frame.skinnedNormals(i);
        if (gpu.hasNormals && !normals.empty()) {
            glBindBuffer(GL_ARRAY_BUFFER, gpu.normals);
            glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(normals.size_bytes()), normals.data());
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_uploadedFrame = &frame;
    m_uploadedRequest = frame.request;
}

void ViewportWidget::uploadTint()
{
    m_tintDirty = false;
    const CharacterEvaluation* evaluation = m_animation.evaluation();
    if (!evaluation)
        return;
    const int selectedNode = m_document.nodeOfJoint(m_document.selectedJoint());
    for (std::size_t i = 0; i < m_gpuMeshes.size(); ++i) {
        const GpuMesh& gpu = m_gpuMeshes[i];
        m_tintScratch.resize(std::size_t(gpu.vertexCount));
        if (gpu.rigid < 0)
            computeJointInfluence(*evaluation, i, selectedNode, m_tintScratch);
        else
            std::fill(m_tintScratch.begin(), m_tintScratch.end(),
                      rigidJointInfluence(evaluation->rigidMeshes()[std::size_t(gpu.rigid)], selectedNode));
        glBindBuffer(GL_ARRAY_BUFFER, gpu.tint);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(m_tintScratch.size() * sizeof(float)), m_tintScratch.data());
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void ViewportWidget::rebuildOverlayLines(const EvaluatedFrame& frame)
{
    m_overlayLines.clear();
    m_jointPoints.clear();
    m_selectedPoints.clear();
    const CharacterEvaluation& evaluation = frame.character->evaluation;
    const FrameBounds& bounds = frame.frame.bounds;
    if (m_boundsVisible && bounds.finite) {
        const BoundsPair& bind = evaluation.bindPose();
        m_overlayLines.addBox(bind.box, kBindBoundsColor);
        if (!bind.sphere.isEmpty())
            m_overlayLines.addSphere(bind.sphere.center, bind.sphere.radius, kBindBoundsColor * 0.8f);
        m_overlayLines.addBox(bounds.box, kLiveBoundsColor);
        if (!bounds.sphere.isEmpty())
            m_overlayLines.addSphere(bounds.sphere.center, bounds.sphere.radius, kLiveBoundsColor * 0.8f);
        // Rigid parts the skeleton carries make the character's volume larger than the skinned one.
        if (bounds.character.box.min != bounds.box.min || bounds.character.box.max != bounds.box.max)
            m_overlayLines.addBox(bounds.character.box, kCharacterBoundsColor);
    }
    if (!m_skeletonVisible)
        return;
    const Character& character = evaluation.character();
    const auto& world = frame.frame.world;
    const int selectedNode = m_document.nodeOfJoint(m_document.selectedJoint());
    const std::vector<std::uint8_t>& isJoint = evaluation.isJoint();
    if (m_helpersOf != &evaluation) {
        // Once per character; the classification is core's, on the rest pose.
        m_helperJoints = classifyHelperJoints(evaluation);
        m_helpersOf = &evaluation;
    }
    for (std::size_t node = 0; node < isJoint.size() && node < world.size(); ++node) {
        if (!isJoint[node])
            continue;
        const glm::vec3 position(world[node][3]);
        const bool selected = int(node) == selectedNode;
        const bool helper = m_helperJoints[node] != 0;
        if (helper && !m_helpersVisible && !selected)
            continue;
        (selected ? m_selectedPoints : m_jointPoints)
            .addVertex(position, selected ? kSelectedColor
                                 : helper ? kHelperBoneColor
                                          : kBoneColor);
        // A bone is the segment from its joint to each child joint: the selected bone's own segments are the
        // ones leaving it (the forearm runs from the elbow to the wrist), which is where its weights are.
        const int parent = character.nodes[node].parent;
        if (parent >= 0 && isJoint[std::size_t(parent)])
            m_overlayLines.addLine(glm::vec3(world[std::size_t(parent)][3]), position,
                                   parent == selectedNode ? kSelectedColor
                                   : helper               ? kHelperBoneColor
                                                          : kBoneColor);
    }
}

void ViewportWidget::resizeGL(int, int)
{
    Q_EMIT cameraChanged(); // the projection (and screen-space sizes) depend on the viewport size
}

void ViewportWidget::drawLines(const LineBatch& batch, unsigned mode, float pointSize, const glm::mat4& viewProjection)
{
    if (batch.empty())
        return;
    m_lineProgram->bind();
    m_lineProgram->setUniformValue("uPointSize", pointSize);
    glUniformMatrix4fv(m_lineProgram->uniformLocation("uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    glBindVertexArray(m_lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, m_lineVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(batch.data().size() * sizeof(float)), batch.data().data(), GL_STREAM_DRAW);
    glDrawArrays(mode, 0, batch.vertexCount());
    glBindVertexArray(0);
}

void ViewportWidget::paintGL()
{
    QElapsedTimer clock;
    clock.start();
    ++m_paints;
    // With timing on, glFinish makes the measured time the real drawing time (the driver may otherwise defer
    // it to the swap); off by default, because waiting for the GPU every frame stalls the GUI thread.
    const auto measure = qScopeGuard([&] {
        if (m_paintTiming)
            glFinish();
        m_paintNs += clock.nsecsElapsed();
    });
    const auto counted = qScopeGuard([this] { m_frameRate.framePainted(m_clockSinceStart.elapsed()); });
    // The legend's QPainter of the previous paint leaves its own GL state behind.
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(0, 0, GLsizei(std::lround(width() * devicePixelRatioF())),
               GLsizei(std::lround(height() * devicePixelRatioF())));
    glClearColor(kBackground.r, kBackground.g, kBackground.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!m_glReady)
        return;
    if (m_meshesDirty)
        createMeshBuffers();
    const EvaluatedFrame* frame = m_animation.frame();
    if (!frame)
        return; // the character's first frame is still being evaluated
    if (m_uploadedFrame != frame || m_uploadedRequest != frame->request)
        uploadPose(*frame);
    if (m_tintDirty)
        uploadTint();
    rebuildOverlayLines(*frame);

    const glm::mat4 viewProjection = projectionMatrix() * m_camera.viewMatrix();
    const glm::vec3 eye = m_camera.eye();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    drawLines(m_grid, GL_LINES, 1.0f, viewProjection);

    m_meshProgram->bind();
    glUniformMatrix4fv(m_meshProgram->uniformLocation("uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    m_meshProgram->setUniformValue("uEye", eye.x, eye.y, eye.z);
    m_meshProgram->setUniformValue("uBaseColor", kBaseColor.r, kBaseColor.g, kBaseColor.b);
    m_meshProgram->setUniformValue("uTintColor", kTintColor.r, kTintColor.g, kTintColor.b);
    // A key light from above, slightly behind the camera's left shoulder, so faces toward the viewer are lit.
    const glm::vec3 light = glm::normalize(glm::normalize(eye - m_camera.target()) + glm::vec3(-0.3f, 0.9f, 0.0f));
    m_meshProgram->setUniformValue("uLightDirection", light.x, light.y, light.z);
    const auto& world = frame->frame.world;
    const std::vector<RigidMeshData>& rigid = frame->character->evaluation.rigidMeshes();
    for (const GpuMesh& mesh : m_gpuMeshes) {
        const glm::mat4 model =
            mesh.rigid >= 0 ? world[std::size_t(rigid[std::size_t(mesh.rigid)].node)] : glm::mat4(1.0f);
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
        glUniformMatrix4fv(m_meshProgram->uniformLocation("uModel"), 1, GL_FALSE, glm::value_ptr(model));
        glUniformMatrix3fv(m_meshProgram->uniformLocation("uNormalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
        m_meshProgram->setUniformValue("uFlatNormals", !mesh.hasNormals);
        glBindVertexArray(mesh.vao);
        if (!mesh.hasNormals)
            glVertexAttrib3f(1, 0.0f, 1.0f, 0.0f);
        glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);

    // Bounds and skeleton are drawn on top: they are read through the mesh.
    glDisable(GL_DEPTH_TEST);
    drawLines(m_overlayLines, GL_LINES, 1.0f, viewProjection);
    drawLines(m_jointPoints, GL_POINTS, 5.0f, viewProjection);
    drawLines(m_selectedPoints, GL_POINTS, 9.0f, viewProjection);
    m_lineProgram->release();
    if (m_legendVisible) {
        // On a GL paint device, into this frame's framebuffer: a QPainter on the widget itself would be
        // redirected (and then covered by the GL image) when the window is grabbed for a screenshot.
        const QImage legend = renderViewportLegend(legendContent(), font(), devicePixelRatioF());
        if (!legend.isNull()) {
            QOpenGLPaintDevice device(size() * devicePixelRatioF());
            device.setDevicePixelRatio(devicePixelRatioF());
            QPainter painter(&device);
            const QSize box = legend.deviceIndependentSize().toSize();
            painter.drawImage(QPoint(8, height() - 8 - box.height()), legend);
        }
    }
}

void ViewportWidget::mousePressEvent(QMouseEvent* event)
{
    m_lastMouse = event->position().toPoint();
    m_pressPosition = m_lastMouse;
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && shift))
        m_drag = Drag::Pan;
    else if (event->button() == Qt::LeftButton)
        m_drag = Drag::Orbit;
    event->accept();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint position = event->position().toPoint();
    const QPoint delta = position - m_lastMouse;
    m_lastMouse = position;
    if (m_drag == Drag::None)
        return;
    if (m_drag == Drag::Orbit)
        m_camera.orbit(float(delta.x()), float(delta.y()));
    else
        m_camera.pan(float(delta.x()), float(delta.y()), float(height()));
    Q_EMIT cameraChanged();
    update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event)
{
    // A left click that did not drag selects the joint under the cursor (or clears the selection).
    const bool click = m_drag == Drag::Orbit && event->button() == Qt::LeftButton &&
                       (event->position().toPoint() - m_pressPosition).manhattanLength() <= kClickSlopPx;
    m_drag = Drag::None;
    if (click)
        selectJointAt(event->position());
    event->accept();
}

int ViewportWidget::jointAt(const QPointF& position) const
{
    const Skin* skin = m_document.mappedSkin();
    const EvaluatedFrame* frame = m_animation.frame();
    if (!skin || !frame)
        return -1;
    const glm::mat4 viewProjection = projectionMatrix() * m_camera.viewMatrix();
    return pickJoint(skin->joints, frame->frame.world, viewProjection, glm::vec2(float(width()), float(height())),
                     glm::vec2(float(position.x()), float(position.y())), kPickRadiusPx);
}

void ViewportWidget::selectJointAt(const QPointF& position)
{
    m_document.setSelectedJoint(jointAt(position));
}

void ViewportWidget::wheelEvent(QWheelEvent* event)
{
    m_camera.zoom(float(event->angleDelta().y()) / 120.0f);
    Q_EMIT cameraChanged();
    update();
    event->accept();
}

} // namespace rigscope::ui
