#pragma once
// Where the user guide is: the README.md (its "User guide" section) of an installed copy (next to the
// executable, then ../share/doc/rigscope relative to it), else the source tree's copy whose path the build
// compiled in. Empty when none exists.

#include <QString>

namespace rigscope::ui {

QString findUserGuide(const QString& applicationDir, const QString& compiledFallback);

// The source tree's README.md as the build saw it (a compile definition; may not exist at run time).
QString compiledUserGuidePath();

} // namespace rigscope::ui
