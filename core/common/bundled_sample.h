#pragma once
// Where the sample character shipped with RigScope is, found at run time from the executable's folder so
// that an installation works from any prefix and the build tree works without installing:
//   1. <applicationDir>/<dataDirFromBin>/rigscope_sample.glb  (installed: bin/ -> ../share/rigscope)
//   2. <applicationDir>/rigscope_sample.glb                   (build tree: copied beside the executable)
// No path of the build machine is compiled in. Returns the clean absolute path of the first regular file
// found, or an empty string when there is none (the caller says so; nothing is thrown).

#include <QString>

namespace rigscope {

inline constexpr const char* kSampleCharacterFileName = "rigscope_sample.glb";

// dataDirFromBin: the data folder relative to the executable's folder, e.g. "../share/rigscope" (the
// build computes it from its install directories).
QString findBundledSample(const QString& applicationDir, const QString& dataDirFromBin);

} // namespace rigscope
