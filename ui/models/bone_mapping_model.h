#pragma once
// The joints of the mapped skin as a tree (a joint's parent is its nearest ancestor node that is also a
// joint of the skin), with the mapping beside each: Bone | Type | Conf. | Set. Reads the document's core
// data in place; setData() on the Type column pushes an AssignBoneType command and changes nothing itself.
// Rows follow the skin's joint order among siblings.
//
// Readability: the Bone column shows the name without its namespace ("mixamorig:LeftArm" -> "LeftArm",
// Maya "a|b" paths -> "b") unless setNamespacesShown(true); the tooltip always has the full name, and the
// bone's rule violations (core/mapping/mapping_checks.h, read from a MappingReview) with a warning icon.
// The Set column is plain text ("hand", empty for the mapper's bones), not a checkbox; the Conf. column
// reads "hand" for those bones too (the panel hides Set). Reverting a bone is a command (RevertBoneToAuto,
// the panel's context menu).

#include <QAbstractItemModel>
#include <QString>

#include <vector>

namespace rigscope::ui {

class CharacterDocument;
class MappingReview;

class BoneMappingModel final : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { NameColumn, TypeColumn, ConfidenceColumn, ByHandColumn, ColumnCount };
    enum Role {
        JointRole = Qt::UserRole + 1, // int: joint index into the skin
        ConfidenceRole,               // float in [0, 1] (readable on any column)
        TypeRole,                     // int: -1 for none or toIndex(HumanBone), either tier (any column)
        ByHandRole,                   // bool: set by the artist (any column)
        ViolationRole,                // bool: the bone breaks a side or hierarchy rule (any column)
        FullNameRole,                 // QString: the node name with its namespace (any column)
    };

    // `document` and `review` must outlive the model.
    BoneMappingModel(CharacterDocument& document, const MappingReview& review, QObject* parent = nullptr);

    bool namespacesShown() const { return m_namespacesShown; }
    void setNamespacesShown(bool shown);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    // Type column, EditRole: an int, -1 for none or toIndex(HumanBone): the seed's 21 keep their
    // toIndex(HumanoidBoneType) values, the 34 second-tier bones follow. Pushes AssignBoneType.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    QModelIndex indexOfJoint(int joint, int column = NameColumn) const;
    static int jointOfIndex(const QModelIndex& index); // -1 for an invalid index
    // The name after the last ':' or '|' (the whole name when that would leave nothing).
    static QString withoutNamespace(const QString& name);

private:
    void rebuild();
    QString declarationName() const; // of the open file's declared mapping ("VRM humanoid", ...)
    void jointChanged(int joint);
    void allJointsChanged();
    const std::vector<int>& childrenOf(int joint) const; // joint -1: the roots

    CharacterDocument& m_document;
    const MappingReview& m_review;
    bool m_namespacesShown = false;
    std::vector<int> m_parentJoint;           // per joint, -1 for roots
    std::vector<int> m_rowInParent;           // per joint
    std::vector<std::vector<int>> m_children; // per joint
    std::vector<int> m_roots;
};

} // namespace rigscope::ui
