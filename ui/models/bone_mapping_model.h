#pragma once
// The joints of the mapped skin as a tree (a joint's parent is its nearest ancestor node that is also a
// joint of the skin), with the mapping beside each: Name | Type | Confidence | By hand. Reads the
// document's core data in place; setData() on the Type column pushes an AssignBoneType command and
// changes nothing itself. Rows follow the skin's joint order among siblings.

#include <QAbstractItemModel>

#include <vector>

namespace rigscope::ui {

class CharacterDocument;

class BoneMappingModel final : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { NameColumn, TypeColumn, ConfidenceColumn, ByHandColumn, ColumnCount };
    enum Role {
        JointRole = Qt::UserRole + 1, // int: joint index into the skin
        ConfidenceRole,               // float in [0, 1] (Confidence column; also readable on any column)
    };

    // `document` must outlive the model.
    explicit BoneMappingModel(CharacterDocument& document, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    // Type column, EditRole: an int, -1 for none or toIndex(HumanoidBoneType). Pushes AssignBoneType.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    QModelIndex indexOfJoint(int joint, int column = NameColumn) const;
    static int jointOfIndex(const QModelIndex& index); // -1 for an invalid index

private:
    void rebuild();
    void jointChanged(int joint);
    const std::vector<int>& childrenOf(int joint) const; // joint -1: the roots

    CharacterDocument& m_document;
    std::vector<int> m_parentJoint;           // per joint, -1 for roots
    std::vector<int> m_rowInParent;           // per joint
    std::vector<std::vector<int>> m_children; // per joint
    std::vector<int> m_roots;
};

} // namespace rigscope::ui
