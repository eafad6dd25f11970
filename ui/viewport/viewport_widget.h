#pragma once
// The 3D view: the posed, skinned character (shaded, the selected joint's skin influence tinted), a grid
// floor, the skeleton drawn on top with the selected joint highlighted, and optional bounds overlays.
// It only uploads and draws: the pose, skinning and bounds come from CharacterPose / core, which the
// owner updates before calling update().
//
// Input: left drag orbits, middle drag or Shift + left drag pans, the wheel zooms, F frames the character.
// GL resources are created in initializeGL and released when the context is about to be destroyed (the
// widget may be re-parented, which recreates the context) or the widget dies.

#include "core/bounds/aabb.h"
#include "ui/viewport/line_batch.h"
#include "ui/viewport/orbit_camera.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>

#include <cstdint>
#include <memory>
#include <vector>

class QOpenGLShaderProgram;

namespace rigscope::ui {

class CharacterDocument;
class CharacterPose;

class ViewportWidget final : public QOpenGLWidget, protected QOpenGLExtraFunctions {
    Q_OBJECT
public:
    // Colours of the bounds overlays (live and bind pose), also used by the legend.
    static constexpr glm::vec3 kLiveBoundsColor{0.25f, 0.95f, 0.45f};
    static constexpr glm::vec3 kBindBoundsColor{1.0f, 0.45f, 0.25f};

    // `document` and `pose` must outlive the widget.
    ViewportWidget(CharacterDocument& document, const CharacterPose& pose, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    OrbitCamera& camera() { return m_camera; }
    const OrbitCamera& camera() const { return m_camera; }
    glm::mat4 viewMatrix() const { return m_camera.viewMatrix(); }
    glm::mat4 projectionMatrix() const;
    // The joint (index into the mapped skin) drawn under `position` (widget pixels), or -1; what a click selects.
    int jointAt(const QPointF& position) const;
    void selectJointAt(const QPointF& position);

    // The live bounds (box and exact sphere of this frame) and the bind-pose bounds, from the pose.
    void setBoundsVisible(bool visible);
    bool isBoundsVisible() const { return m_boundsVisible; }
    void setSkeletonVisible(bool visible);
    bool isSkeletonVisible() const { return m_skeletonVisible; }

    // False until initializeGL ran; the reason when the GL context or a shader failed (shown in the view).
    bool isGlReady() const { return m_glReady; }
    QString glError() const { return m_glError; }

public Q_SLOTS:
    void frameAll();
    // The pose changed: redraw with the new vertices.
    void poseChanged();
    // The pose was rebuilt for a new character: recreate the mesh buffers and frame it.
    void characterReplaced();

Q_SIGNALS:
    void cameraChanged();

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    struct GpuMesh {
        unsigned vao = 0;
        unsigned positions = 0;
        unsigned normals = 0;
        unsigned tint = 0;
        unsigned indices = 0;
        int indexCount = 0;
        int vertexCount = 0;
        bool hasNormals = false;
        int rigidNode = -1; // -1: skinned (positions are world space, re-uploaded per pose); else the node
                            // whose world matrix places this unskinned primitive (uploaded once)
    };
    GpuMesh createGpuMesh(const float* positions, const float* normals, std::size_t vertexCount,
                          const std::uint32_t* indices, std::size_t indexCount, bool dynamic);

    void releaseGl();
    void createMeshBuffers();
    void releaseMeshBuffers();
    void uploadPose();
    void uploadTint();
    void rebuildOverlayLines();
    void drawLines(const LineBatch& batch, unsigned mode, float pointSize, const glm::mat4& viewProjection);

    CharacterDocument& m_document;
    const CharacterPose& m_pose;
    OrbitCamera m_camera;

    bool m_glReady = false;
    QString m_glError;
    std::unique_ptr<QOpenGLShaderProgram> m_meshProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_lineProgram;
    std::vector<GpuMesh> m_gpuMeshes;
    unsigned m_lineVao = 0;
    unsigned m_lineVbo = 0;

    bool m_meshesDirty = true; // the character changed: buffers must be recreated
    bool m_tintDirty = true;
    std::uint64_t m_uploadedSerial = ~std::uint64_t(0);

    bool m_boundsVisible = true;
    bool m_skeletonVisible = true;
    LineBatch m_grid;
    LineBatch m_overlayLines; // bounds and skeleton bones
    LineBatch m_jointPoints;
    LineBatch m_selectedPoints;
    std::vector<float> m_tintScratch;
    std::vector<char> m_isJoint; // per node: a joint of some skin (built with the mesh buffers)

    QPoint m_lastMouse;
    QPoint m_pressPosition;
    static constexpr int kClickSlopPx = 4;        // a press and release this close is a click, not a drag
    static constexpr float kPickRadiusPx = 12.0f; // how near a joint's dot a click must land
    enum class Drag { None, Orbit, Pan } m_drag = Drag::None;
};

} // namespace rigscope::ui
