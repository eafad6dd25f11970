#pragma once
// The animation timeline: a horizontal QSlider with a tick under the groove at every key time it is
// given (fractions of the clip, 0 = start, 1 = end), painted at exactly the position the handle takes
// for that time. It keeps a minimum width (kMinimumWidth px) so a narrow dock never collapses it to a
// handle. The ticks are data, not computed here: the panel passes core's key times.

#include <QSlider>

#include <vector>

namespace rigscope::ui {

class KeyTickSlider final : public QSlider {
    Q_OBJECT
public:
    static constexpr int kMinimumWidth = 160;

    explicit KeyTickSlider(QWidget* parent = nullptr);

    // Fractions in [0, 1] (others are dropped). Repaints.
    void setKeyFractions(std::vector<float> fractions);
    const std::vector<float>& keyFractions() const { return m_fractions; }
    // The x pixel (widget coordinates) of the handle's centre at slider value `value`: where a tick goes.
    int positionOfValue(int value) const;

    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<float> m_fractions;
};

} // namespace rigscope::ui
