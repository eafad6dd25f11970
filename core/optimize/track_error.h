#pragma once
// How far apart two sampled values of one track are, in the unit of the track's path:
//  - translation, scale, weights: the Euclidean distance of the two vectors (file units; scale factor;
//    morph weight);
//  - rotation: the angle of the rotation taking one to the other, in radians (q and -q are the same
//    rotation), or, when errorDistance > 0, the displacement that angle causes to a point at that distance
//    from the joint: the chord 2 * errorDistance * sin(angle / 2), in file units.
// Inputs are sampled values (rotations as unit quaternions x, y, z, w, as sampleChannel writes them).

#include "core/rig/character.h"

#include <algorithm>
#include <cmath>

namespace rigscope {

inline double trackValueError(AnimationPath path, int components, const float* a, const float* b, double errorDistance)
{
    if (path == AnimationPath::Rotation && components == 4) {
        double dot = 0.0;
        for (int i = 0; i < 4; ++i)
            dot += double(a[i]) * double(b[i]);
        const double sign = dot < 0.0 ? -1.0 : 1.0;
        double chord2 = 0.0;
        for (int i = 0; i < 4; ++i) {
            const double d = double(a[i]) - sign * double(b[i]);
            chord2 += d * d;
        }
        // For unit quaternions at 4D angle phi the chord is 2 sin(phi / 2) and the rotation angle is 2 phi;
        // asin of the chord stays accurate for tiny angles where acos(dot) does not.
        const double halfChord = std::min(1.0, std::sqrt(chord2) * 0.5);
        const double angle = 4.0 * std::asin(halfChord);
        if (errorDistance > 0.0)
            return 2.0 * errorDistance * std::sin(angle * 0.5);
        return angle;
    }
    double sum = 0.0;
    for (int i = 0; i < components; ++i) {
        const double d = double(a[i]) - double(b[i]);
        sum += d * d;
    }
    return std::sqrt(sum);
}

} // namespace rigscope
