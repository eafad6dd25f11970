#pragma once
// Animation level of detail: how large a bounding sphere appears on screen, and whether an animation
// should be ticked at that size.
//
// Camera conventions are OpenGL's (glm): the view matrix maps world to eye space (camera at the origin
// looking down -z) and must be rigid up to a uniform scale; the projection is either perspective
// (row 3 = (0, 0, -1, 0), as glm::perspective / glm::frustum build it, any aspect, off-centre allowed) or
// orthographic (row 3 = (0, 0, 0, 1)). The viewport is in pixels. Other projections are a caller mistake.

#include "core/bounds/bounding_sphere.h"

#include <glm/glm.hpp>

namespace rigscope {

struct ScreenSize {
    double areaPixels = 0.0;     // px^2: area of the projected outline (the whole outline, also off screen)
    double diameterPixels = 0.0; // px: diameter of the circle of that area, 2 sqrt(area / pi); on the view axis
                                 // (square pixels) the outline is a circle and this is its diameter
    bool reachesBehind = false;  // the sphere reaches the camera plane or behind the near plane (perspective):
                                 // its outline is unbounded or clipped; it is always ticked
};

// The exact projected area. Perspective: the outline of a sphere is the ellipse where its tangent cone
// from the eye meets the image plane; with eye-space centre c, radius r and z = -c.z (depth):
// area = pi * r^2 * sqrt(|c|^2 - r^2) / (z^2 - r^2)^(3/2) on the plane at unit distance, times the
// pixel area of a unit square of that plane (|det| of the projection's 2x2 x/y block * width * height / 4).
// Orthographic: a circle of radius r, scaled the same way. `near` is the near-plane distance (> 0) for
// the behind test; a sphere with z - r < near reaches behind.
ScreenSize projectedSphereArea(const Sphere& sphere, const glm::mat4& view, const glm::mat4& projection,
                               const glm::vec2& viewportPixels, float near);

// A sphere of `radius` whose centre is `distance` ahead of a perspective camera on its view axis, with a
// vertical field of view `fovY` (radians, in (0, pi)) over `viewportHeight` pixels (square pixels): the
// diameter of its outline in px, 2 * r / sqrt(d^2 - r^2) * (H / 2) / tan(fovY / 2). Infinity when the
// camera is inside or on the sphere (d <= r). radius >= 0, distance >= 0.
double onAxisSphereDiameterPixels(double radius, double distance, double fovY, double viewportHeight);

// The exact inverse: the distance at which that sphere's outline is `diameterPixels` (> 0) across,
// r * sqrt(1 + (H / (D * tan(fovY / 2)))^2). Beyond it the sphere is smaller.
double onAxisDistanceForDiameter(double radius, double diameterPixels, double fovY, double viewportHeight);

// The engine approximation the exact area replaces: the sphere's screen radius taken as
// max(P[0][0], P[1][1]) / 2 * r / max(1, distance) in screen fractions, its circle area times the viewport
// width and height. On the view axis and far away it agrees with the exact area (for a square viewport);
// off axis it is low by cos^3 of the angle off the axis (24% at 24 degrees), more near the screen edges.
double circleApproximationArea(const Sphere& sphere, const glm::mat4& view, const glm::mat4& projection,
                               const glm::vec2& viewportPixels);

// The tick decision on the projected diameter, with hysteresis so a character hovering at the threshold
// does not flicker: a ticking animation stops when its diameter drops below `thresholdPixels`, a stopped one
// restarts when it reaches restartPixels() = thresholdPixels * (1 + hysteresis). A sphere that reaches
// behind the camera is always ticked.
struct AnimationLod {
    double thresholdPixels = 32.0; // px (a diameter)
    double hysteresis = 0.25;      // fraction of the threshold, >= 0
    bool ticking = true;           // the current decision (starts ticking)

    // Updates and returns the decision for this frame.
    bool update(const ScreenSize& size);
    double restartPixels() const { return thresholdPixels * (1.0 + hysteresis); } // px
    // The camera distance (world units) beyond which a sphere of `radius` on the view axis stops being
    // ticked: onAxisDistanceForDiameter at the threshold.
    double stopDistance(double radius, double fovY, double viewportHeight) const
    {
        return onAxisDistanceForDiameter(radius, thresholdPixels, fovY, viewportHeight);
    }
};

} // namespace rigscope
