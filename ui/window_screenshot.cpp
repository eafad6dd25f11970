#include "ui/window_screenshot.h"

#include "core/output/atomic_write.h"

#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"
#include "ui/panels/optimize_panel.h"
#include "ui/viewport/viewport_widget.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPixmap>
#include <QBuffer>

namespace rigscope::ui {

Result<void> saveWindowScreenshot(MainWindow& window, const QString& path, int timeoutMs)
{
    const std::string file = path.toStdString();
    QElapsedTimer clock;
    clock.start();
    while (!window.isVisible() || !window.viewport()->isGlReady()) {
        if (clock.elapsed() > timeoutMs)
            return Error{file, {}, "the window was not shown in time (is there a display? try xvfb-run)"};
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    if (window.document().hasCharacter() && !window.animation().waitForFrame(timeoutMs))
        return Error{file, {}, "the frame was not evaluated in time"};
    if (!window.optimizePanel()->waitForAnalysis(timeoutMs))
        return Error{file, {}, "the reduction analysis did not finish in time"};
    // Two more turns of the event loop: the panels and the viewport repaint with what just arrived.
    for (int i = 0; i < 3; ++i)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    const QImage image = window.grab().toImage();
    if (image.isNull())
        return Error{file, {}, "the window could not be grabbed"};
    QByteArray png;
    QBuffer buffer(&png);
    if (!buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG"))
        return Error{file, {}, "the picture could not be encoded as PNG"};
    // The one atomic writer of core: on failure the old file stays and the error says the system's reason.
    return writeFileAtomically(file, std::string_view(png.constData(), std::size_t(png.size())));
}

} // namespace rigscope::ui
