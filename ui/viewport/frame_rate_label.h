#pragma once
// The status bar's frame rate: the frames the viewport painted in the last second, read twice a second
// ("— fps" when it is idle; see FrameRateCounter). Measured paints, not a timer's nominal rate.

#include <QLabel>
#include <QTimer>

namespace rigscope::ui {

class ViewportWidget;

class FrameRateLabel final : public QLabel {
    Q_OBJECT
public:
    // `viewport` must outlive the label.
    explicit FrameRateLabel(const ViewportWidget& viewport, QWidget* parent = nullptr);

    // Reads the viewport's count now (the timer calls it; tests too).
    void refresh();

private:
    const ViewportWidget& m_viewport;
    QTimer m_timer;
};

} // namespace rigscope::ui
