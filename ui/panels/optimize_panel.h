#pragma once
// Keyframe reduction: choose a mode (meep / lossless / lossy) and the lossy tolerances, see per clip and
// per track what the reduction removes (core/optimize KeyframeOptimizer run on a copy of the character;
// the open character is never changed), and write the optimized clips into a new file (atomic, never over
// the open file). Statistics are recomputed when the settings or the character change.

#include "core/io/gltf_document.h"
#include "core/rig/character.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTreeView;

namespace rigscope::ui {

class CharacterDocument;
class OptimizeStatsModel;
class UserInteraction;

class OptimizePanel final : public QWidget {
    Q_OBJECT
public:
    // `document` and `interaction` must outlive the panel.
    OptimizePanel(CharacterDocument& document, UserInteraction& interaction, QWidget* parent = nullptr);

    OptimizeStatsModel* model() const { return m_model; }
    QComboBox* modeBox() const { return m_mode; }
    QDoubleSpinBox* toleranceBox() const { return m_tolerance; }
    QDoubleSpinBox* rotationBox() const { return m_rotation; }
    QDoubleSpinBox* errorDistanceBox() const { return m_errorDistance; }
    // True when the last analysis ran (a character with clips is open and its file could be read).
    bool hasResult() const { return m_optimized.has_value(); }

public Q_SLOTS:
    void analyse();
    // Asks for a file name and writes the optimized character there. True when written.
    bool writeOptimizedFile();

private:
    void updateControls();

    CharacterDocument& m_document;
    UserInteraction& m_interaction;
    OptimizeStatsModel* m_model;
    QComboBox* m_mode;
    QDoubleSpinBox* m_tolerance;
    QDoubleSpinBox* m_rotation;
    QDoubleSpinBox* m_errorDistance;
    QLabel* m_summary;
    QTreeView* m_tree;
    std::optional<GltfDocument> m_source; // the open file as read for export (read once per character)
    std::optional<Character> m_optimized; // the last analysis' result
};

} // namespace rigscope::ui
