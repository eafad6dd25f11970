#pragma once
// The 3D view: the posed, skinned character (shaded, the selected joint's skin influence tinted), a grid
// floor, the skeleton drawn on top with the selected joint highlighted, and optional bounds overlays.
// It only uploads and draws: the frames (pose, skinned vertices, bounds) are evaluated by core on the
// AnimationController's worker thread; what to frame and the weight tint come from core/evaluation/viewing.h.
// Per frame only the skinned positions and normals are uploaded; the tint only when the selection changes.
//
// Input: left drag orbits, middle drag or Shift + left drag pans, the wheel zooms; the View menu's actions
// (see view_actions.h) frame the selected bone (F) or the character (Home) and set the view angle and the
// projection. Helper bones (core classifyHelperJoints: IK targets, poles) are drawn dimmed, or hidden.
// A legend of the colours in use is painted over the GL drawing with QPainter; every paint is counted for
// the frame rate readout (framesPaintedInLastSecond).
// GL resources are created in initializeGL and released when the context is about to be destroyed (the
// widget may be re-parented, which recreates the context) or the widget dies.

#include "core/bounds/aabb.h"
#include "ui/viewport/line_batch.h"
#include "ui/viewport/frame_rate_counter.h"
#include "ui/viewport/orbit_camera.h"
#include "ui/viewport/viewport_legend.h"

#include <QElapsedTimer>

#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>

#include <cstdint>
#include <memory>
#include <vector>

class QOpenGLShaderProgram;

namespace rigscope::ui {

class AnimationController;
class CharacterDocument;
struct EvaluatedFrame;

class ViewportWidget final : public QOpenGLWidget, protected QOpenGLExtraFunctions {
    Q_OBJECT
public:
    // Colours of the bounds overlays (live and bind pose), also used by the legend.
    static constexpr glm::vec3 kLiveBoundsColor{0.25f, 0.95f, 0.45f};
    static constexpr glm::vec3 kBindBoundsColor{1.0f, 0.45f, 0.25f};

    static constexpr glm::vec3 kCharacterBoundsColor{0.35f, 0.75f, 1.0f};
    static constexpr glm::vec3 kBoneColor{0.35f, 0.80f, 1.0f};
    static constexpr glm::vec3 kHelperBoneColor{0.24f, 0.36f, 0.44f}; // the bone colour, dimmed to the background
    static constexpr glm::vec3 kSelectedColor{1.0f, 0.90f, 0.15f};
    static constexpr glm::vec3 kBaseColor{0.72f, 0.70f, 0.66f}; // the mesh: weight 0 of the heat map
    static constexpr glm::vec3 kTintColor{1.0f, 0.35f, 0.10f};  // weight 1

    // `document` and `animation` must outlive the widget.
    ViewportWidget(CharacterDocument& document, const AnimationController& animation, QWidget* parent = nullptr);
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
    // Helper bones (IK targets, poles) drawn dimmed (visible) or not at all; a selected helper is always drawn.
    void setHelperBonesVisible(bool visible);
    bool areHelperBonesVisible() const { return m_helpersVisible; }
    // Per node of the open character: 1 for a helper joint (empty before the first frame).
    const std::vector<std::uint8_t>& helperJoints() const { return m_helperJoints; }
    void setLegendVisible(bool visible);
    bool isLegendVisible() const { return m_legendVisible; }
    // What the legend lists for the current frame and settings.
    LegendContent legendContent() const;
    void setOrthographic(bool orthographic);
    bool isOrthographic() const { return m_camera.isOrthographic(); }
    // Frames painted in the last second (for the status bar's frame rate; 0 when idle).
    int framesPaintedInLastSecond() const;

    // Total time spent in paintGL since the widget was made, in nanoseconds (for the stall measurements:
    // software OpenGL's drawing is the machine's cost, reported apart from ours), and the paints counted.
    qint64 paintNanoseconds() const { return m_paintNs; }
    // Waits for the GPU at the end of every paint so that paintNanoseconds() is the drawing time (benchmarks).
    void setPaintTimingEnabled(bool enabled) { m_paintTiming = enabled; }
    int paintCount() const { return m_paints; }

    // False until initializeGL ran; the reason when the GL context or a shader failed (shown in the view).
    bool isGlReady() const { return m_glReady; }
    QString glError() const { return m_glError; }

public Q_SLOTS:
    void frameAll();
    // Frames the selected joint (jointFramingBox: the joint, its children, the vertices it moves), or the
    // whole character when no joint is selected.
    void frameSelection();
    void setViewAngle(rigscope::ui::OrbitCamera::ViewAngle angle);
    // A newer frame arrived: redraw with its vertices.
    void showNewFrame();
    // A new character: recreate the mesh buffers and frame it when its first frame arrives.
    void replaceCharacter();

Q_SIGNALS:
    void cameraChanged();
    void boundsVisibleChanged(bool visible);

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

    void wheelEvent(QWheelEvent* event) override;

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
        int rigid = -1; // -1: skinned (positions are world space, re-uploaded per frame); else the index of
                        // the CharacterEvaluation rigid mesh, placed by its node's world matrix (uploaded once)
    };
    GpuMesh createGpuMesh(const float* positions, const float* normals, std::size_t vertexCount,
                          const std::uint32_t* indices, std::size_t indexCount, bool dynamic);

    void releaseGl();
    void createMeshBuffers();
    void releaseMeshBuffers();
    void rebuildGrid();
    void uploadPose(const EvaluatedFrame& frame);
    void uploadTint();
    void rebuildOverlayLines(const EvaluatedFrame& frame);
    void drawLines(const LineBatch& batch, unsigned mode, float pointSize, const glm::mat4& viewProjection);

    CharacterDocument& m_document;
    const AnimationController& m_animation;
    OrbitCamera m_camera;

    bool m_glReady = false;
    QString m_glError;
    std::unique_ptr<QOpenGLShaderProgram> m_meshProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_lineProgram;
    QMetaObject::Connection m_contextGoing; // the context's aboutToBeDestroyed: released in ~ViewportWidget
    std::vector<GpuMesh> m_gpuMeshes;
    unsigned m_lineVao = 0;
    unsigned m_lineVbo = 0;

    bool m_meshesDirty = true; // the character changed: buffers must be recreated
    bool m_tintDirty = true;
    bool m_frameOnNextFrame = true;        // frame the camera (and place the grid) once the first frame arrives
    const void* m_uploadedFrame = nullptr; // the frame (EvaluatedFrame) whose vertices are on the GPU
    std::uint64_t m_uploadedRequest = ~std::uint64_t(0);

    bool m_boundsVisible = true;
    bool m_skeletonVisible = true;
    bool m_helpersVisible = true;
    bool m_legendVisible = true;
    std::vector<std::uint8_t> m_helperJoints; // per node, of the character m_helpersOf was built for
    const void* m_helpersOf = nullptr;
    FrameRateCounter m_frameRate;
    QElapsedTimer m_clockSinceStart;
    LineBatch m_grid;
    LineBatch m_overlayLines; // bounds and skeleton bones
    LineBatch m_jointPoints;
    LineBatch m_selectedPoints;
    std::vector<float> m_tintScratch;

    qint64 m_paintNs = 0;
    bool m_paintTiming = false;
    int m_paints = 0;
    QPoint m_lastMouse;
    QPoint m_pressPosition;
    static constexpr int kClickSlopPx = 4;        // a press and release this close is a click, not a drag
    static constexpr float kPickRadiusPx = 12.0f; // how near a joint's dot a click must land
    enum class Drag { None, Orbit, Pan } m_drag = Drag::None;
};

} // namespace rigscope::ui
