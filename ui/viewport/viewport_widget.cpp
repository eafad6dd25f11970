#include "ui/viewport/viewport_widget.h"

#include "core/picking/joint_picking.h"

#include "ui/animation/character_pose.h"
#include "ui/document/character_document.h"
#include "ui/viewport/shaders.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLShaderProgram>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace rigscope::ui {

namespace {

constexpr glm::vec3 kBackground{0.15f, 0.16f, 0.18f};
constexpr glm::vec3 kBaseColor{0.72f, 0.70f, 0.66f};
constexpr glm::vec3 kTintColor{1.0f, 0.35f, 0.10f};
constexpr glm::vec3 kBoneColor{0.35f, 0.80f, 1.0f};
constexpr glm::vec3 kSelectedColor{1.0f, 0.90f, 0.15f};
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

} // namespace

ViewportWidget::ViewportWidget(CharacterDocument& document, const CharacterPose& pose, QWidget* parent)
    : QOpenGLWidget(parent), m_document(document), m_pose(pose)
{
    setFormat(viewportFormat());
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    connect(&m_document, &CharacterDocument::selectedJointChanged, this, [this] {
        m_tintDirty = true;
        update();
    });
}

ViewportWidget::~ViewportWidget()
{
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
    m_boundsVisible = visible;
    update();
}

void ViewportWidget::setSkeletonVisible(bool visible)
{
    m_skeletonVisible = visible;
    update();
}

void ViewportWidget::frameAll()
{
    // The skinned vertices and the joints: helper bones (IK targets, props) may lie outside the mesh.
    Aabb box = m_pose.box();
    if (const Character* character = m_pose.character()) {
        const auto& world = m_pose.worldMatrices();
        for (const Skin& skin : character->skins)
            for (int node : skin.joints)
                if (node >= 0 && node < static_cast<int>(world.size()))
                    box.extend(glm::vec3(world[std::size_t(node)][3]));
        // Unskinned parts, by the corners of their boxes placed by their nodes.
        for (std::size_t node = 0; node < character->nodes.size() && node < world.size(); ++node) {
            const int mesh = character->nodes[node].mesh;
            if (mesh < 0 || mesh >= static_cast<int>(character->meshes.size()))
                continue;
            for (const Primitive& primitive : character->meshes[std::size_t(mesh)].primitives) {
                if (character->nodes[node].skin >= 0 && primitive.isSkinned())
                    continue;
                Aabb local;
                for (const glm::vec3& p : primitive.positions)
                    local.extend(p);
                if (local.isEmpty())
                    continue;
                for (int corner = 0; corner < 8; ++corner) {
                    const glm::vec3 c(corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                                      corner & 4 ? local.max.z : local.min.z);
                    box.extend(glm::vec3(world[node] * glm::vec4(c, 1.0f)));
                }
            }
        }
    }
    m_camera.frame(box);
    Q_EMIT cameraChanged();
    update();
}

void ViewportWidget::poseChanged()
{
    update();
}

void ViewportWidget::characterReplaced()
{
    m_meshesDirty = true;
    m_tintDirty = true;
    frameAll();
}

void ViewportWidget::initializeGL()
{
    initializeOpenGLFunctions();
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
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
    m_uploadedSerial = ~std::uint64_t(0);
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
    // Skinned meshes first (index i matches m_pose.meshes()[i]); their positions come with every pose.
    for (const SkinnedMeshData& mesh : m_pose.meshes())
        m_gpuMeshes.push_back(
            createGpuMesh(nullptr, nullptr, mesh.vertexCount(), mesh.indices.data(), mesh.indices.size(), true));
    for (std::size_t i = 0; i < m_gpuMeshes.size(); ++i)
        if (!m_pose.meshes()[i].normals.empty()) {
            m_gpuMeshes[i].hasNormals = true;
            glBindBuffer(GL_ARRAY_BUFFER, m_gpuMeshes[i].normals);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m_pose.meshes()[i].normals.size() * sizeof(float)), nullptr,
                         GL_DYNAMIC_DRAW);
            glBindVertexArray(m_gpuMeshes[i].vao);
            glEnableVertexAttribArray(1);
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
            glBindVertexArray(0);
        }
    // Unskinned primitives (props, robot parts parented to bones) are placed by their node's world matrix.
    if (const Character* character = m_pose.character()) {
        for (std::size_t node = 0; node < character->nodes.size(); ++node) {
            const int meshIndex = character->nodes[node].mesh;
            if (meshIndex < 0 || meshIndex >= static_cast<int>(character->meshes.size()))
                continue;
            for (const Primitive& primitive : character->meshes[std::size_t(meshIndex)].primitives) {
                if ((character->nodes[node].skin >= 0 && primitive.isSkinned()) || primitive.mode != 4 ||
                    primitive.positions.empty())
                    continue;
                const bool normals = primitive.normals.size() == primitive.positions.size();
                GpuMesh gpu = createGpuMesh(&primitive.positions[0].x, normals ? &primitive.normals[0].x : nullptr,
                                            primitive.positions.size(), primitive.indices.data(),
                                            primitive.indices.size(), false);
                gpu.rigidNode = static_cast<int>(node);
                m_gpuMeshes.push_back(gpu);
            }
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_meshesDirty = false;
    m_tintDirty = true;
    m_uploadedSerial = ~std::uint64_t(0);

    m_isJoint.assign(m_pose.worldMatrices().size(), 0);
    if (const Character* character = m_pose.character())
        for (const Skin& skin : character->skins)
            for (int node : skin.joints)
                if (node >= 0 && node < static_cast<int>(m_isJoint.size()))
                    m_isJoint[std::size_t(node)] = 1;

    // The grid sits under the character's feet in the pose it was loaded in.
    m_grid.clear();
    const Aabb& box = m_pose.box();
    const float extent = box.isEmpty() ? 2.0f : std::max({box.size().x, box.size().y, box.size().z});
    const glm::vec3 center = box.isEmpty() ? glm::vec3(0.0f) : box.center();
    const float floor = box.isEmpty() ? 0.0f : box.min.y;
    const float cell = gridCellSize(extent);
    m_grid.addGrid(std::round(center.x / cell) * cell, std::round(center.z / cell) * cell, floor, cell, 10, kGridColor,
                   kGridMajorColor);
}

void ViewportWidget::uploadPose()
{
    for (std::size_t i = 0; i < m_gpuMeshes.size() && i < m_pose.meshes().size(); ++i) {
        const GpuMesh& gpu = m_gpuMeshes[i];
        if (gpu.rigidNode >= 0)
            continue;
        const std::span<const float> positions = m_pose.positions(i);
        glBindBuffer(GL_ARRAY_BUFFER, gpu.positions);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(positions.size_bytes()), positions.data());
        if (gpu.hasNormals) {
            const std::span<const float> normals = m_pose.normals(i);
            glBindBuffer(GL_ARRAY_BUFFER, gpu.normals);
            glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(normals.size_bytes()), normals.data());
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_uploadedSerial = m_pose.serial();
}

void ViewportWidget::uploadTint()
{
    const int selectedNode = m_document.nodeOfJoint(m_document.selectedJoint());
    const Character* character = m_pose.character();
    const auto& meshes = m_pose.meshes();
    for (std::size_t i = 0; i < m_gpuMeshes.size() && i < meshes.size(); ++i) {
        const SkinnedMeshData& mesh = meshes[i];
        // Each mesh indexes its own skin's joints: find the selected node among them.
        int joint = -1;
        if (character && selectedNode >= 0 && mesh.skin >= 0) {
            const auto& joints = character->skins[static_cast<std::size_t>(mesh.skin)].joints;
            for (std::size_t j = 0; j < joints.size(); ++j)
                if (joints[j] == selectedNode)
                    joint = static_cast<int>(j);
        }
        m_tintScratch.assign(mesh.vertexCount(), 0.0f);
        if (joint >= 0) {
            for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
                for (std::size_t k = 0; k < 4; ++k)
                    if (mesh.joints[v * 4 + k] == joint)
                        m_tintScratch[v] += mesh.weights[v * 4 + k];
        }
        glBindBuffer(GL_ARRAY_BUFFER, m_gpuMeshes[i].tint);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(m_tintScratch.size() * sizeof(float)), m_tintScratch.data());
    }
    // An unskinned part follows its nearest joint ancestor rigidly: fully tinted when that is the selection.
    for (std::size_t i = meshes.size(); i < m_gpuMeshes.size() && character; ++i) {
        int node = m_gpuMeshes[i].rigidNode;
        for (std::size_t steps = 0; node >= 0 && steps < character->nodes.size(); ++steps) {
            if (m_isJoint[std::size_t(node)])
                break;
            node = character->nodes[std::size_t(node)].parent;
        }
        m_tintScratch.assign(std::size_t(m_gpuMeshes[i].vertexCount), node >= 0 && node == selectedNode ? 1.0f : 0.0f);
        glBindBuffer(GL_ARRAY_BUFFER, m_gpuMeshes[i].tint);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(m_tintScratch.size() * sizeof(float)), m_tintScratch.data());
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_tintDirty = false;
}

void ViewportWidget::rebuildOverlayLines()
{
    m_overlayLines.clear();
    m_jointPoints.clear();
    m_selectedPoints.clear();
    if (m_boundsVisible) {
        const PoseBounds& bounds = m_pose.bounds();
        m_overlayLines.addBox(bounds.bindBox, kBindBoundsColor);
        if (!bounds.bindSphere.isEmpty())
            m_overlayLines.addSphere(bounds.bindSphere.center, bounds.bindSphere.radius, kBindBoundsColor * 0.8f);
        m_overlayLines.addBox(bounds.box, kLiveBoundsColor);
        if (!bounds.sphere.isEmpty())
            m_overlayLines.addSphere(bounds.sphere.center, bounds.sphere.radius, kLiveBoundsColor * 0.8f);
    }
    const Character* character = m_pose.character();
    if (!m_skeletonVisible || !character)
        return;
    const auto& world = m_pose.worldMatrices();
    const int selectedNode = m_document.nodeOfJoint(m_document.selectedJoint());
    const std::vector<char>& isJoint = m_isJoint;
    for (std::size_t node = 0; node < isJoint.size() && node < world.size(); ++node) {
        if (!isJoint[node])
            continue;
        const glm::vec3 position(world[node][3]);
        const bool selected = int(node) == selectedNode;
        (selected ? m_selectedPoints : m_jointPoints).addVertex(position, selected ? kSelectedColor : kBoneColor);
        const int parent = character->nodes[node].parent;
        if (parent >= 0 && isJoint[std::size_t(parent)])
            m_overlayLines.addLine(glm::vec3(world[std::size_t(parent)][3]), position,
                                   selected ? kSelectedColor : kBoneColor);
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
    glClearColor(kBackground.r, kBackground.g, kBackground.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!m_glReady)
        return;
    if (m_meshesDirty)
        createMeshBuffers();
    if (m_uploadedSerial != m_pose.serial())
        uploadPose();
    if (m_tintDirty)
        uploadTint();
    rebuildOverlayLines();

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
    const auto& world = m_pose.worldMatrices();
    for (const GpuMesh& mesh : m_gpuMeshes) {
        const glm::mat4 model = mesh.rigidNode >= 0 && mesh.rigidNode < static_cast<int>(world.size())
                                    ? world[std::size_t(mesh.rigidNode)]
                                    : glm::mat4(1.0f);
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
    if (!skin)
        return -1;
    const glm::mat4 viewProjection = projectionMatrix() * m_camera.viewMatrix();
    return pickJoint(skin->joints, m_pose.worldMatrices(), viewProjection, glm::vec2(float(width()), float(height())),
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

void ViewportWidget::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_F) {
        frameAll();
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

} // namespace rigscope::ui
