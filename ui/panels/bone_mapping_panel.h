#pragma once
// The bone mapping panel: the joint tree with each bone's type (edited in place through a combo), the
// mapper's confidence and whether it was set by hand; the algorithm choice (changing it re-maps as one
// undoable step); the missing types and the mapper's findings. Its selection is the document's selected
// joint, both ways.

#include <QWidget>

class QComboBox;
class QLabel;
class QListView;
class QAction;
class QHBoxLayout;
class QTreeView;

namespace rigscope::ui {

class BoneMappingModel;
class CharacterDocument;
class FindingsModel;

class BoneMappingPanel final : public QWidget {
    Q_OBJECT
public:
    // `document` must outlive the panel.
    explicit BoneMappingPanel(CharacterDocument& document, QWidget* parent = nullptr);

    QTreeView* treeView() const { return m_tree; }
    QComboBox* algorithmBox() const { return m_algorithm; }
    BoneMappingModel* model() const { return m_model; }
    FindingsModel* findingsModel() const { return m_findingsModel; }
    // A compact button for one of the owner's actions (profile import/export, extras), following the
    // action's enabled state; `shortText` replaces the menu text, which is too long for the panel.
    void addActionButton(QAction* action, const QString& shortText);

private:
    void syncFromDocument();
    void updateMissing();
    void selectJointInTree(int joint);

    CharacterDocument& m_document;
    BoneMappingModel* m_model;
    FindingsModel* m_findingsModel;
    QTreeView* m_tree;
    QComboBox* m_algorithm;
    QLabel* m_missing;
    QListView* m_findings;
    QHBoxLayout* m_buttons;
};

} // namespace rigscope::ui
