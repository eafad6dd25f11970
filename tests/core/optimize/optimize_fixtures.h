#pragma once
// Shared by the optimizer tests: building channels, comparing sampled curves, running the validator.

#include "core/io/gltf_document.h"
#include "core/optimize/keyframe_optimizer.h"
#include "core/rig/character.h"

#include <QString>

#include <cstdint>
#include <random>
#include <vector>

namespace rigscope::test {

Channel makeChannel(AnimationPath path, Interpolation interpolation, int components, std::vector<float> times,
                    std::vector<float> values);

// Distance in units in the last place between two floats (0 for equal, huge for NaN/sign mismatch).
std::uint64_t ulpDistance(float a, float b);

// Times at which two versions of a channel are compared: every key time, the float just before and just after
// it, segment midpoints and quarter points, and `randomCount` random times over [first - 1, last + 1].
std::vector<float> probeTimes(const Channel& channel, std::mt19937& random, int randomCount = 64);

// Largest per-component ulp distance between the two channels sampled at `times`.
std::uint64_t maxUlpDifference(const Channel& a, const Channel& b, const std::vector<float>& times);

// Largest trackValueError between the two channels sampled densely: keys plus `perSegment` points inside every
// segment of `a`.
double denseMaxError(const Channel& a, const Channel& b, int perSegment, double errorDistance = 0.0);

// A file through the whole optimize path: read, import, reduce with `options`, measure the export's bytes
// (measureExportBytes: stats carry the real per-track and file bytes), write `output` (.glb, else .gltf;
// quantised when options.quantize), read it back and import it again. qFatal on any failure: the tests
// using it are about the results, not about refusals.
struct OptimizedRoundTrip {
    GltfDocument source;
    Character original;
    Character optimized; // as reduced, before writing
    FileStats stats;
    GltfDocument written;
    Character reimported;
    std::uint64_t inputBytes = 0;   // size of `input` on disk
    std::uint64_t writtenBytes = 0; // size of `output` on disk
};
OptimizedRoundTrip optimizeWriteAndReimport(const QString& input, const OptimizeOptions& options,
                                            const QString& output);

struct ValidatorReport {
    bool ran = false; // false: RIGSCOPE_GLTF_VALIDATOR unset (message says so) or node failed
    int errors = -1;
    QString message; // the validator's JSON line, or why it did not run
};
ValidatorReport runGltfValidator(const QString& file);

} // namespace rigscope::test

// Validates `file` with the Khronos glTF-Validator: fails under CI (CI=true) when the validator is not
// configured, skips locally with a message.
#define RIGSCOPE_VALIDATE_GLTF(file)                                                                                   \
    do {                                                                                                               \
        const ::rigscope::test::ValidatorReport report_ = ::rigscope::test::runGltfValidator(file);                    \
        if (!report_.ran) {                                                                                            \
            if (qgetenv("CI") == "true")                                                                               \
                QFAIL(qPrintable(report_.message));                                                                    \
            QSKIP(qPrintable(report_.message));                                                                        \
        }                                                                                                              \
        QVERIFY2(report_.errors == 0, qPrintable(report_.message));                                                    \
    } while (false)

// Validates `output`, written from `input`: third-party inputs may carry errors of their own
// (RobotExpressive's weights do not sum to 1), so then `output` must only add none.
#define RIGSCOPE_VALIDATE_NO_NEW_ERRORS(input, output)                                                                 \
    do {                                                                                                               \
        const ::rigscope::test::ValidatorReport before_ = ::rigscope::test::runGltfValidator(input);                   \
        if (before_.ran && before_.errors > 0) {                                                                       \
            const ::rigscope::test::ValidatorReport after_ = ::rigscope::test::runGltfValidator(output);               \
            QVERIFY2(after_.ran, qPrintable(after_.message));                                                          \
            QVERIFY2(after_.errors <= before_.errors, qPrintable(after_.message));                                     \
        } else {                                                                                                       \
            RIGSCOPE_VALIDATE_GLTF(output);                                                                            \
        }                                                                                                              \
    } while (false)
