#include "ui/viewport/orbit_camera.h"

#include <glm/gtc/constants.hpp>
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
    // Up from the yaw's horizontal right vector rather than world +Y: the same basis as lookAt with +Y
    // everywhere else, and still defined when looking straight down (the Top view).
    const glm::vec3 right(std::cos(m_yaw), 0.0f, -std::sin(m_yaw));
    const glm::vec3 forward = glm::normalize(m_target - eye());
    return glm::lookAt(eye(), m_target, glm::cross(right, forward));
}

float OrbitCamera::nearPlane() const
{
    return std::max(m_distance * 0.01f, 1e-5f);
}

float OrbitCamera::farPlane() const
{
    return m_distance * 100.0f + 1.0f;
}

float OrbitCamera::halfHeightAtTarget() const
{
    return m_distance * std::tan(m_fovY * 0.5f);
}

glm::mat4 OrbitCamera::projectionMatrix(float aspect) const
{
    aspect = std::max(aspect, 1e-3f);
    if (m_projection == Projection::Perspective)
        return glm::perspective(m_fovY, aspect, nearPlane(), farPlane());
    // The depth range reaches behind the eye too: orthographic zoom moves the eye closer without shrinking
    // what is in front of it, and nothing should be cut by the near plane then.
    const float h = halfHeightAtTarget();
    return glm::ortho(-h * aspect, h * aspect, -h, h, -farPlane(), farPlane());
}

void OrbitCamera::setViewAngle(ViewAngle angle)
{
    switch (angle) {
    case ViewAngle::Front: m_yaw = 0.0f, m_pitch = 0.0f; break;
    case ViewAngle::Side: m_yaw = glm::half_pi<float>(), m_pitch = 0.0f; break;
    case ViewAngle::Top: m_yaw = 0.0f, m_pitch = glm::half_pi<float>(); break;
    case ViewAngle::ThreeQuarter: m_yaw = kDefaultYaw, m_pitch = kDefaultPitch; break;
    }
}

void OrbitCamera::orbit(float dxPixels, float dyPixels)
{
    m_yaw -= dxPixels * kRadiansPerPixel;
    m_pitch = std::clamp(m_pitch + dyPixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeightPixels)
{
    // Move the target so that the point under the cursor stays under it at the target's depth.
    const float unitsPerPixel = 2.0f * halfHeightAtTarget() / std::max(viewportHeightPixels, 1.0f);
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
