#include "ui/models/bone_mapping_model.h"

#include "ui/commands/assign_bone_type.h"
#include "ui/document/character_document.h"

#include <QBrush>
#include <QPalette>

namespace rigscope::ui {

namespace {

QString typeName(const std::optional<HumanoidBoneType>& type)
{
    if (!type)
        return QStringLiteral("none");
    const std::string_view text = toString(*type);
    return QString::fromLatin1(text.data(), qsizetype(text.size()));
}

} // namespace

BoneMappingModel::BoneMappingModel(CharacterDocument& document, QObject* parent)
    : QAbstractItemModel(parent), m_document(document)
{
    rebuild();
    connect(&m_document, &CharacterDocument::characterChanged, this, [this] {
        beginResetModel();
        rebuild();
        endResetModel();
    });
    connect(&m_document, &CharacterDocument::assignmentChanged, this, &BoneMappingModel::jointChanged);
    connect(&m_document, &CharacterDocument::mappingReset, this, [this] {
        for (int joint = 0; joint < static_cast<int>(m_parentJoint.size()); ++joint)
            jointChanged(joint);
    });
}

void BoneMappingModel::rebuild()
{
    const int count = m_document.jointCount();
    m_parentJoint.assign(static_cast<std::size_t>(count), -1);
    m_rowInParent.assign(static_cast<std::size_t>(count), 0);
    m_children.assign(static_cast<std::size_t>(count), {});
    m_roots.clear();
    const Character& character = m_document.character();
    for (int joint = 0; joint < count; ++joint) {
        // Walk up the node hierarchy to the nearest ancestor that is a joint of this skin. The importer
        // refuses cycles, but the walk is bounded by the node count anyway.
        int node = m_document.nodeOfJoint(joint);
        int parentJoint = -1;
        for (std::size_t steps = 0; node >= 0 && steps < character.nodes.size(); ++steps) {
            node = character.nodes[static_cast<std::size_t>(node)].parent;
            parentJoint = m_document.jointOfNode(node);
            if (parentJoint >= 0)
                break;
        }
        if (parentJoint == joint) // a skin listing the same node twice; show it flat
            parentJoint = -1;
        m_parentJoint[std::size_t(joint)] = parentJoint;
        std::vector<int>& siblings = parentJoint < 0 ? m_roots : m_children[std::size_t(parentJoint)];
        m_rowInParent[std::size_t(joint)] = static_cast<int>(siblings.size());
        siblings.push_back(joint);
    }
}

const std::vector<int>& BoneMappingModel::childrenOf(int joint) const
{
    return joint < 0 ? m_roots : m_children[static_cast<std::size_t>(joint)];
}

int BoneMappingModel::jointOfIndex(const QModelIndex& index)
{
    return index.isValid() ? static_cast<int>(index.internalId()) - 1 : -1;
}

QModelIndex BoneMappingModel::indexOfJoint(int joint, int column) const
{
    if (joint < 0 || joint >= static_cast<int>(m_parentJoint.size()) || column < 0 || column >= ColumnCount)
        return {};
    return createIndex(m_rowInParent[std::size_t(joint)], column, quintptr(joint + 1));
}

QModelIndex BoneMappingModel::index(int row, int column, const QModelIndex& parent) const
{
    if (column < 0 || column >= ColumnCount || row < 0)
        return {};
    if (parent.isValid() && parent.column() != 0)
        return {};
    const std::vector<int>& children = childrenOf(jointOfIndex(parent));
    if (row >= static_cast<int>(children.size()))
        return {};
    return createIndex(row, column, quintptr(children[std::size_t(row)] + 1));
}

QModelIndex BoneMappingModel::parent(const QModelIndex& child) const
{
    const int joint = jointOfIndex(child);
    if (joint < 0 || joint >= static_cast<int>(m_parentJoint.size()))
        return {};
    return indexOfJoint(m_parentJoint[std::size_t(joint)], NameColumn);
}

int BoneMappingModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid() && parent.column() != 0)
        return 0;
    return static_cast<int>(childrenOf(jointOfIndex(parent)).size());
}

int BoneMappingModel::columnCount(const QModelIndex&) const
{
    return ColumnCount;
}

QVariant BoneMappingModel::data(const QModelIndex& index, int role) const
{
    const int joint = jointOfIndex(index);
    if (joint < 0 || joint >= m_document.jointCount())
        return {};
    const BoneAssignment& bone = m_document.mapping().bones[std::size_t(joint)];
    if (role == JointRole)
        return joint;
    if (role == ConfidenceRole)
        return bone.confidence;
    switch (index.column()) {
    case NameColumn:
        if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
            return m_document.jointName(joint);
        break;
    case TypeColumn:
        if (role == Qt::DisplayRole)
            return typeName(bone.type);
        if (role == Qt::EditRole)
            return bone.type ? toIndex(*bone.type) : -1;
        if (role == Qt::ForegroundRole && !bone.type)
            return QBrush(QPalette().color(QPalette::Disabled, QPalette::Text));
        break;
    case ConfidenceColumn:
        if (role == Qt::DisplayRole)
            return bone.type ? QString::number(double(bone.confidence), 'f', 2) : QString();
        if (role == Qt::TextAlignmentRole)
            return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
        break;
    case ByHandColumn:
        if (role == Qt::CheckStateRole)
            return bone.setByHand ? Qt::Checked : Qt::Unchecked;
        if (role == Qt::ToolTipRole)
            return bone.setByHand ? tr("Set by hand") : tr("Set by the mapper");
        break;
    default: break;
    }
    return {};
}

bool BoneMappingModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const int joint = jointOfIndex(index);
    if (joint < 0 || joint >= m_document.jointCount() || index.column() != TypeColumn || role != Qt::EditRole)
        return false;
    bool isInt = false;
    const int typeIndex = value.toInt(&isInt);
    if (!isInt || typeIndex < -1 || typeIndex >= kHumanoidBoneTypeCount)
        return false;
    const std::optional<HumanoidBoneType> type =
        typeIndex < 0 ? std::nullopt : std::optional(allHumanoidBoneTypes()[std::size_t(typeIndex)]);
    const BoneAssignment& current = m_document.mapping().bones[std::size_t(joint)];
    if (current.type == type && current.setByHand)
        return true; // nothing would change: no empty undo step
    m_document.undoStack()->push(new AssignBoneType(m_document, joint, type));
    return true;
}

Qt::ItemFlags BoneMappingModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == TypeColumn)
        flags |= Qt::ItemIsEditable;
    if (index.column() != NameColumn)
        flags |= Qt::ItemNeverHasChildren;
    return flags;
}

QVariant BoneMappingModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn: return tr("Bone");
    case TypeColumn: return tr("Type");
    case ConfidenceColumn: return tr("Confidence");
    case ByHandColumn: return tr("By hand");
    default: return {};
    }
}

void BoneMappingModel::jointChanged(int joint)
{
    if (joint < 0 || joint >= static_cast<int>(m_parentJoint.size()))
        return;
    Q_EMIT dataChanged(indexOfJoint(joint, TypeColumn), indexOfJoint(joint, ByHandColumn));
}

} // namespace rigscope::ui
