#pragma once
// Where the bundled sample character is: an installed copy is preferred (next to the executable, then
// ../share/rigscope relative to it, as `make install` lays it out), then the copy in the source tree whose
// path the build compiled in. Empty when none exists.

#include <QString>

namespace rigscope::ui {

inline constexpr const char* kSampleFileName = "rigscope_sample.glb";

QString findSampleCharacter(const QString& applicationDir, const QString& compiledFallback);

} // namespace rigscope::ui
