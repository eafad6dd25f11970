#pragma once
// A turntable camera around a target point: yaw about world +Y, pitch clamped short of the poles while
// orbiting (the Top view sits exactly on the pole, which the view basis handles), distance along the view
// direction. Angles in radians, distances in the character's units (metres for glTF), pixel arguments in
// device-independent pixels of the viewport.
//
// Projection: perspective, or orthographic with the half-height the perspective view has at the target's
// depth (distance * tan(fovY / 2)), so switching keeps the target's apparent size, and zoom and pan behave
// the same in both.

#include "core/bounds/aabb.h"

#include <glm/glm.hpp>

namespace rigscope::ui {

class OrbitCamera {
public:
    enum class Projection { Perspective, Orthographic };
    // The glTF convention: +Y up, a character faces +Z. Front looks at its face (from +Z), Side at its left
    // side (from +X), Top down from +Y; ThreeQuarter is the default view, from the front, right and above.
    enum class ViewAngle { Front, Side, Top, ThreeQuarter };

    glm::vec3 eye() const;
    glm::mat4 viewMatrix() const;
    // With a near/far range that follows the distance, so small and huge characters both work.
    glm::mat4 projectionMatrix(float aspect) const;
    float nearPlane() const;
    float farPlane() const;

    Projection projection() const { return m_projection; }
    void setProjection(Projection projection) { m_projection = projection; }
    bool isOrthographic() const { return m_projection == Projection::Orthographic; }
    // Half the view's height at the target's depth, in character units (the orthographic half-height).
    float halfHeightAtTarget() const;
    // Turns the camera to a preset angle around the same target at the same distance.
    void setViewAngle(ViewAngle angle);

    void orbit(float dxPixels, float dyPixels);
    void pan(float dxPixels, float dyPixels, float viewportHeightPixels);
    // steps > 0 moves closer (one mouse-wheel notch is one step).
    void zoom(float steps);
    // Looks at the box from the current direction, at a distance where it fills the view. An empty box
    // frames a 2-unit cube at the origin.
    void frame(const Aabb& box);

    float fovY() const { return m_fovY; }
    float distance() const { return m_distance; }
    glm::vec3 target() const { return m_target; }
    float yaw() const { return m_yaw; }
    float pitch() const { return m_pitch; }

private:
    glm::vec3 m_target{0.0f, 1.0f, 0.0f};
    float m_distance = 4.0f;
    float m_yaw = kDefaultYaw;
    float m_pitch = kDefaultPitch;
    float m_fovY = glm::radians(40.0f);
    Projection m_projection = Projection::Perspective;

    static constexpr float kDefaultYaw = 0.5f;
    static constexpr float kDefaultPitch = 0.25f;
};

} // namespace rigscope::ui
