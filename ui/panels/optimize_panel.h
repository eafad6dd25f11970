#pragma once
// Keyframe reduction: choose a mode (meep / lossless / lossy) and the lossy tolerances, see per clip and
// per track what the reduction removes (a table, and a bar chart of keys before/after for the bones with the
// most keys), and write the optimized clips into a new file (atomic, never over
// the open file). The analysis (core/optimize KeyframeOptimizer over a copy of the clips and node names,
// never the meshes; the open character is never changed) runs on a worker thread, debounced while the
// settings change; a newer request supersedes an older one, whose result is dropped. The file's own
// document (held by the CharacterDocument) gives the component types and is what the export writes back.
// A/B: with an AnimationController set, the reduced clips can play on the character instead of the
// originals, with the per-frame maximum joint error (world space, metres) shown.

#include "core/rig/character.h"

#include <cstdint>

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QTimer;
class QDoubleSpinBox;
class QLabel;
class QTreeView;

namespace rigscope::ui {

class AnimationController;
class CharacterDocument;
class OptimizeStatsModel;
class ReductionChart;
class UserInteraction;

class OptimizePanel final : public QWidget {
    Q_OBJECT
public:
    // `document` and `interaction` must outlive the panel.
    OptimizePanel(CharacterDocument& document, UserInteraction& interaction, QWidget* parent = nullptr);

    OptimizeStatsModel* model() const { return m_model; }
    // Keys before/after of the bones with the most keys, from the last analysis.
    ReductionChart* chart() const { return m_chart; }
    QComboBox* modeBox() const { return m_mode; }
    QDoubleSpinBox* toleranceBox() const { return m_tolerance; }
    QDoubleSpinBox* rotationBox() const { return m_rotation; }
    QDoubleSpinBox* errorDistanceBox() const { return m_errorDistance; }
    // True when the last analysis finished (a character with clips, opened from a file, is open).
    bool hasResult() const { return m_optimized != nullptr; }
    // The last analysis' reduced clips (with node names only), or null while none.
    const std::shared_ptr<const Character>& reducedCharacter() const { return m_optimized; }
    bool isAnalysing() const { return m_running; }
    // Processes events until no analysis is pending (tests, and writing right after a change).
    bool waitForAnalysis(int timeoutMs = 60000);

    // A/B playback: the panel hands every analysis' reduced clips to `animation` (which must outlive the
    // panel), its toggle plays them instead of the originals, and it shows each frame's joint error.
    void setAnimation(AnimationController* animation);
    QCheckBox* playReducedBox() const { return m_playReduced; }
    QString jointErrorText() const;

public Q_SLOTS:
    // Schedules an analysis with the current settings (debounced).
    void analyse();
    // Asks for a file name and writes the optimized character there. True when written.
    bool writeOptimizedFile();

private:
    void updateControls();
    void startAnalysis();
    void publishReduction();
    void showJointError();

    CharacterDocument& m_document;
    UserInteraction& m_interaction;
    OptimizeStatsModel* m_model;
    QComboBox* m_mode;
    QDoubleSpinBox* m_tolerance;
    QDoubleSpinBox* m_rotation;
    QDoubleSpinBox* m_errorDistance;
    QLabel* m_summary;
    QTreeView* m_tree;
    ReductionChart* m_chart;
    QTimer* m_debounce;
    std::uint64_t m_generation = 0; // of the latest request; older results are dropped
    bool m_running = false;
    bool m_rerun = false;                         // settings changed while an analysis ran
    std::shared_ptr<const Character> m_optimized; // the last analysis' result (clips and node names only)
    AnimationController* m_animation = nullptr;
    QCheckBox* m_playReduced;
    QLabel* m_jointError;
};

} // namespace rigscope::ui
