#include "ui/viewport/orbit_camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace rigscope::ui {

namespace {
constexpr float kRadiansPerPixel = 0.008f;
constexpr float kMaxPitch = 1.55f; // just short of 90 degrees: lookAt degenerates at the pole
constexpr float kMinDistance = 1e-4f;
constexpr float kMaxDistance = 1e7f;
} // namespace

glm::vec3 OrbitCamera::eye() const
{
    const glm::vec3 direction(std::cos(m_pitch) * std::sin(m_yaw), std::sin(m_pitch),
                              std::cos(m_pitch) * std::cos(m_yaw));
    return m_target + direction * m_distance;
}

glm::mat4 OrbitCamera::viewMatrix() const
{
    return glm::lookAt(eye(), m_target, glm::vec3(0.0f, 1.0f, 0.0f));
}

float OrbitCamera::nearPlane() const
{
    return std::max(m_distance * 0.01f, 1e-5f);
}

float OrbitCamera::farPlane() const
{
    return m_distance * 100.0f + 1.0f;
}

glm::mat4 OrbitCamera::projectionMatrix(float aspect) const
{
    return glm::perspective(m_fovY, std::max(aspect, 1e-3f), nearPlane(), farPlane());
}

void OrbitCamera::orbit(float dxPixels, float dyPixels)
{
    m_yaw -= dxPixels * kRadiansPerPixel;
    m_pitch = std::clamp(m_pitch + dyPixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeightPixels)
{
    // Move the target so that the point under the cursor stays under it at the target's depth.
    const float unitsPerPixel = 2.0f * m_distance * std::tan(m_fovY * 0.5f) / std::max(viewportHeightPixels, 1.0f);
    const glm::mat4 view = viewMatrix();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
    m_target += (-right * dxPixels + up * dyPixels) * unitsPerPixel;
}

void OrbitCamera::zoom(float steps)
{
    m_distance = std::clamp(m_distance * std::pow(0.85f, steps), kMinDistance, kMaxDistance);
}

void OrbitCamera::frame(const Aabb& box)
{
    glm::vec3 center(0.0f);
    float radius = 1.0f;
    if (!box.isEmpty()) {
        center = box.center();
        radius = std::max(glm::length(box.size()) * 0.5f, 1e-3f);
    }
    m_target = center;
    // The distance at which a sphere of that radius touches the vertical field of view, plus a margin.
    m_distance = radius / std::sin(m_fovY * 0.5f) * 1.05f;
}

} // namespace rigscope::ui
