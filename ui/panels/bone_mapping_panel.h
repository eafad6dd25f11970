#pragma once
// The bone mapping panel: the joint tree with each bone's type (edited in place through a combo), the
// mapper's confidence and whether it was set by hand; the algorithm choice (changing it re-maps as one
// undoable step); the missing types and the mapper's findings. Its selection is the document's selected
// joint, both ways.

#include <QWidget>

class QComboBox;
class QLabel;
class QListView;
class QToolBar;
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
    // For the owner's profile actions (import/export/extras).
    QToolBar* toolBar() const { return m_toolBar; }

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
    QToolBar* m_toolBar;
};

} // namespace rigscope::ui
