#pragma once
// A turntable camera around a target point: yaw about world +Y, pitch clamped short of the poles,
// distance along the view direction. Angles in radians, distances in the character's units (metres for
// glTF), pixel arguments in device-independent pixels of the viewport.

#include "core/bounds/aabb.h"

#include <glm/glm.hpp>

namespace rigscope::ui {

class OrbitCamera {
public:
    glm::vec3 eye() const;
    glm::mat4 viewMatrix() const;
    // Perspective with a near/far range that follows the distance, so small and huge characters both work.
    glm::mat4 projectionMatrix(float aspect) const;
    float nearPlane() const;
    float farPlane() const;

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
    float m_yaw = 0.5f;
    float m_pitch = 0.25f;
    float m_fovY = glm::radians(40.0f);
};

} // namespace rigscope::ui
