#pragma once
// A picture of the whole window once everything in it is drawn: the current frame evaluated and on
// screen, the reduction analysis finished. For `rigscope --screenshot` and the user guide's pictures.

#include "core/common/result.h"

#include <QString>

namespace rigscope::ui {

class MainWindow;

// Waits (processing events, at most `timeoutMs`) until the window is exposed, its frame is drawn and the
// panels' workers are idle, then writes the window as PNG to `path` atomically (QSaveFile). The Error
// names the file and the reason (a timeout, an unwritable folder, a full disk).
Result<void> saveWindowScreenshot(MainWindow& window, const QString& path, int timeoutMs = 60000);

} // namespace rigscope::ui
