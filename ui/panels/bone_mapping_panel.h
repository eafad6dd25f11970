#pragma once
// The bone mapping panel: the joint tree with each bone's type (edited in place through a combo that marks
// the types other bones have), the mapper's confidence and who set it; a filter (text, and mapped /
// unmapped / low confidence / rule broken) that keeps the tree parents of matches; the algorithm choice
// (changing it re-maps as one undoable step), with a banner while the seed-compatible mapper is selected
// saying what it is and how many of its answers break the side or hierarchy rules; Mirror left/right; a
// context menu per bone (Revert to Auto, Clear Type); the findings as they stand after every edit, and the
// body diagram. Its selection is the document's selected joint, both ways.

#include "core/mapping/bone_mapping.h"
#include "core/session/resolve_mapping.h"

#include <QWidget>

class QAction;
class QCheckBox;
class QComboBox;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QListView;
class QPushButton;
class QTreeView;

namespace rigscope::ui {

class BodyDiagram;
class BoneFilterModel;
class BoneMappingModel;
class CharacterDocument;
class FindingsModel;
class MappingReview;
class SecondTierCoverage;

class BoneMappingPanel final : public QWidget {
    Q_OBJECT
public:
    // `document` must outlive the panel.
    explicit BoneMappingPanel(CharacterDocument& document, QWidget* parent = nullptr);

    QTreeView* treeView() const { return m_tree; }
    QComboBox* algorithmBox() const { return m_algorithm; }
    BoneMappingModel* model() const { return m_model; }
    BoneFilterModel* filterModel() const { return m_filter; }
    FindingsModel* findingsModel() const { return m_findingsModel; }
    const MappingReview& review() const { return *m_review; }
    BodyDiagram* bodyDiagram() const { return m_body; }
    QLineEdit* filterEdit() const { return m_filterText; }
    QComboBox* statusFilterBox() const { return m_filterStatus; }
    QCheckBox* namespaceToggle() const { return m_showNamespaces; }
    // Checked while the file's own mapping (VRM humanoid, boneType extras) is used; shown only for such files.
    QCheckBox* fileMappingToggle() const { return m_useFileMapping; }
    // The banner shown while the seed-compatible (meep) mapper is selected; hidden otherwise.
    QLabel* seedBanner() const { return m_banner; }
    QLabel* missingLabel() const { return m_missing; }
    // The second tier's coverage (fingers, eyes, jaw, upper chest) under the first's, collapsed by default.
    SecondTierCoverage* secondTierCoverage() const { return m_secondTier; }
    // A compact button for one of the owner's actions (profile import/export, extras), following the
    // action's enabled state; `shortText` replaces the menu text, which is too long for the panel.
    void addActionButton(QAction* action, const QString& shortText);

    // The context menu's edits on one joint, as undo commands (also used by the menu itself).
    void revertJointToAuto(int joint);
    void clearJointType(int joint);
    // Swaps left and right types over the whole mapping (MirrorBoneMapping).
    void mirrorMapping();
    // Maps the skin again with `algorithm` on a worker thread, then pushes RemapBones with the result. The
    // algorithm box is disabled meanwhile; a result for a character that was replaced is dropped.
    void remapInBackground(const MappingRequest& request);
    bool isRemapping() const { return m_remapping; }

private:
    void syncFromDocument();
    void updateMissing();
    void updateBanner();
    void selectJointInTree(int joint);
    void showContextMenu(const QPoint& position);

    CharacterDocument& m_document;
    MappingReview* m_review;
    BoneMappingModel* m_model;
    BoneFilterModel* m_filter;
    FindingsModel* m_findingsModel;
    QTreeView* m_tree;
    QComboBox* m_algorithm;
    QLabel* m_banner;
    QLabel* m_missing;
    QLineEdit* m_filterText;
    QComboBox* m_filterStatus;
    QCheckBox* m_showNamespaces;
    QCheckBox* m_useFileMapping;
    QPushButton* m_mirror;
    QListView* m_findings;
    BodyDiagram* m_body;
    SecondTierCoverage* m_secondTier;
    QHBoxLayout* m_buttons;
    bool m_followingDocument = false; // the tree follows the document's selection: do not echo it back
    bool m_remapping = false;
};

} // namespace rigscope::ui
