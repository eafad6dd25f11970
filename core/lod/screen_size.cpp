#include "core/lod/screen_size.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace rigscope {

namespace {

[[maybe_unused]] bool isPerspective(const glm::mat4& p)
{
    return p[2][3] == -1.0f && p[3][3] == 0.0f && p[0][3] == 0.0f && p[1][3] == 0.0f;
}

bool isOrthographic(const glm::mat4& p)
{
    return p[2][3] == 0.0f && p[3][3] == 1.0f && p[0][3] == 0.0f && p[1][3] == 0.0f;
}

// Pixel area of a unit square of the image plane at unit distance (perspective) or of eye space
// (orthographic): the x/y block of the projection maps it to NDC, the viewport maps NDC to pixels.
double pixelsPerUnitArea(const glm::mat4& p, const glm::vec2& viewport)
{
    const double det = double(p[0][0]) * p[1][1] - double(p[1][0]) * p[0][1];
    return std::abs(det) * double(viewport.x) * double(viewport.y) / 4.0;
}

// The view must be rigid up to a uniform scale, which scales the radius.
void toEye(const Sphere& sphere, const glm::mat4& view, glm::dvec3& center, double& radius)
{
    center = glm::dvec3(view * glm::vec4(sphere.center, 1.0f));
    const double scale = glm::length(glm::dvec3(view[0]));
    radius = double(sphere.radius) * scale;
}

double equalAreaDiameter(double area)
{
    return 2.0 * std::sqrt(area / std::numbers::pi);
}

} // namespace

double onAxisSphereDiameterPixels(double radius, double distance, double fovY, double viewportHeight)
{
    assert(radius >= 0.0 && distance >= 0.0 && fovY > 0.0 && fovY < std::numbers::pi);
    if (distance <= radius)
        return std::numeric_limits<double>::infinity();
    // The tangent cone's half angle a has sin a = r / d; the outline's radius on the plane at unit distance
    // is tan a = r / sqrt(d^2 - r^2), and that plane spans tan(fovY / 2) over half the viewport height.
    const double planeRadius = radius / std::sqrt(distance * distance - radius * radius);
    return 2.0 * planeRadius * (0.5 * viewportHeight) / std::tan(0.5 * fovY);
}

double onAxisDistanceForDiameter(double radius, double diameterPixels, double fovY, double viewportHeight)
{
    assert(radius >= 0.0 && diameterPixels > 0.0 && fovY > 0.0 && fovY < std::numbers::pi);
    const double ratio = viewportHeight / (diameterPixels * std::tan(0.5 * fovY)); // = sqrt(d^2 - r^2) / r
    return radius * std::sqrt(1.0 + ratio * ratio);
}

ScreenSize projectedSphereArea(const Sphere& sphere, const glm::mat4& view, const glm::mat4& projection,
                               const glm::vec2& viewportPixels, float near)
{
    assert(isPerspective(projection) || isOrthographic(projection));
    assert(near > 0.0f);
    ScreenSize size;
    if (sphere.isEmpty())
        return size;
    glm::dvec3 c;
    double r = 0.0;
    toEye(sphere, view, c, r);
    const double depth = -c.z;
    size.reachesBehind = depth - r < double(near);
    const double scale = pixelsPerUnitArea(projection, viewportPixels);
    if (isOrthographic(projection)) {
        size.areaPixels = std::numbers::pi * r * r * scale;
        size.diameterPixels = equalAreaDiameter(size.areaPixels);
        return size;
    }
    const double z2 = depth * depth, r2 = r * r;
    if (z2 <= r2 || depth <= 0.0) {
        // The tangent cone reaches the camera plane: the outline is a parabola or hyperbola, unbounded.
        size.reachesBehind = true;
        size.areaPixels = size.diameterPixels = std::numeric_limits<double>::infinity();
        return size;
    }
    const double l2 = glm::dot(c, c);
    size.areaPixels = std::numbers::pi * r2 * std::sqrt(l2 - r2) / std::pow(z2 - r2, 1.5) * scale;
    size.diameterPixels = equalAreaDiameter(size.areaPixels);
    return size;
}

double circleApproximationArea(const Sphere& sphere, const glm::mat4& view, const glm::mat4& projection,
                               const glm::vec2& viewportPixels)
{
    if (sphere.isEmpty())
        return 0.0;
    glm::dvec3 c;
    double r = 0.0;
    toEye(sphere, view, c, r);
    const double multiple = 0.5 * std::max(double(projection[0][0]), double(projection[1][1]));
    const double screenRadius = multiple * r / std::max(1.0, glm::length(c));
    return std::numbers::pi * screenRadius * screenRadius * double(viewportPixels.x) * double(viewportPixels.y);
}

bool AnimationLod::update(const ScreenSize& size)
{
    assert(hysteresis >= 0.0);
    if (size.reachesBehind)
        ticking = true;
    else if (ticking)
        ticking = size.diameterPixels >= thresholdPixels;
    else
        ticking = size.diameterPixels >= restartPixels();
    return ticking;
}

} // namespace rigscope
