#include "ui/models/bone_mapping_model.h"

#include "ui/commands/assign_bone_type.h"
#include "ui/document/character_document.h"
#include "ui/models/mapping_review.h"

#include <QApplication>
#include <QStyle>

#include <QBrush>
#include <QPalette>

namespace rigscope::ui {

namespace {

QString typeName(const std::optional<HumanBone>& bone)
{
    if (!bone)
        return QStringLiteral("none");
    const std::string_view text = toString(*bone);
    return QString::fromLatin1(text.data(), qsizetype(text.size()));
}

int typeIndexOf(const BoneAssignment& bone)
{
    const std::optional<HumanBone> human = bone.human();
    return human ? toIndex(*human) : -1;
}

} // namespace

BoneMappingModel::BoneMappingModel(CharacterDocument& document, const MappingReview& review, QObject* parent)
    : QAbstractItemModel(parent), m_document(document), m_review(review)
{
    rebuild();
    connect(&m_document, &CharacterDocument::characterChanged, this, [this] {
        beginResetModel();
        rebuild();
        endResetModel();
    });
    // One edit can make or mend violations on other bones (a parent type moved): after every review, every
    // row is refreshed. The review runs on the same document signals, before this (it was connected first).
    connect(&m_review, &MappingReview::reviewed, this, &BoneMappingModel::allJointsChanged);
}

void BoneMappingModel::setNamespacesShown(bool shown)
{
    if (shown == m_namespacesShown)
        return;
    m_namespacesShown = shown;
    allJointsChanged();
}

QString BoneMappingModel::withoutNamespace(const QString& name)
{
    const qsizetype cut = std::max(name.lastIndexOf(QLatin1Char(':')), name.lastIndexOf(QLatin1Char('|')));
    return cut < 0 || cut + 1 >= name.size() ? name : name.mid(cut + 1);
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
    switch (role) {
    case JointRole: return joint;
    case ConfidenceRole: return bone.confidence;
    case TypeRole: return typeIndexOf(bone);
    case ByHandRole: return bone.setByHand;
    case ViolationRole: return !m_review.violationsOf(joint).isEmpty();
    case FullNameRole: return m_document.jointName(joint);
    default: break;
    }
    const QPalette palette = QApplication::palette();
    switch (index.column()) {
    case NameColumn: {
        const QString name = m_document.jointLabel(joint);
        if (role == Qt::DisplayRole)
            return m_namespacesShown ? name : withoutNamespace(name);
        if (role == Qt::ToolTipRole) {
            const QStringList violations = m_review.violationsOf(joint);
            return violations.isEmpty() ? name : name + QLatin1Char('\n') + violations.join(QLatin1Char('\n'));
        }
        if (role == Qt::DecorationRole && !m_review.violationsOf(joint).isEmpty())
            return QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
        break;
    }
    case TypeColumn:
        if (role == Qt::DisplayRole)
            return typeName(bone.human());
        if (role == Qt::EditRole)
            return typeIndexOf(bone);
        if (role == Qt::ToolTipRole) {
            const QStringList violations = m_review.violationsOf(joint);
            return violations.isEmpty() ? tr("Double-click to choose the type") : violations.join(QLatin1Char('\n'));
        }
        if (role == Qt::ForegroundRole && !bone.human())
            return QBrush(palette.color(QPalette::Disabled, QPalette::Text));
        break;
    case ConfidenceColumn:
        // An artist's bone has no mapper confidence to show: it says "hand" (the panel hides the Set column
        // to give the Bone column its room, so this is where the artist sees it).
        if (role == Qt::DisplayRole && bone.setByHand)
            return tr("hand");
        if (role == Qt::DisplayRole && bone.declaredByFile)
            return tr("file");
        if (role == Qt::DisplayRole)
            return bone.human() ? QString::number(double(bone.confidence), 'f', 2) : QString();
        if (role == Qt::TextAlignmentRole)
            return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
        if (role == Qt::ForegroundRole && bone.human() && !bone.setByHand && !bone.declaredByFile &&
            bone.confidence < kLowMappingConfidence)
            return QBrush(QColor(0xd0, 0x70, 0x00)); // amber: a guess to look at
        if (role == Qt::ToolTipRole && bone.setByHand)
            return tr("Set by hand (right-click: Revert to Auto)");
        if (role == Qt::ToolTipRole && bone.declaredByFile)
            return tr("Declared by the file itself (%1)").arg(declarationName());
        if (role == Qt::ToolTipRole && bone.human())
            return bone.confidence < kLowMappingConfidence ? tr("Low confidence: check this bone")
                                                           : tr("Mapper confidence");
        break;
    case ByHandColumn:
        // Only the artist's bones are marked: a column of "auto" would take room and say little.
        if (role == Qt::DisplayRole)
            return bone.setByHand ? tr("hand") : bone.declaredByFile ? tr("file") : QString();
        if (role == Qt::ToolTipRole)
            return bone.setByHand        ? tr("Set by hand (right-click: Revert to Auto)")
                   : bone.declaredByFile ? tr("Declared by the file itself (%1)").arg(declarationName())
                                         : tr("Set by the mapper");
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
    if (!isInt || typeIndex < -1 || typeIndex >= kHumanBoneCount)
        return false;
    const BoneAssignment& current = m_document.mapping().bones[std::size_t(joint)];
    if (typeIndexOf(current) == typeIndex && current.setByHand)
        return true; // nothing would change: no empty undo step
    if (typeIndex < 0)
        m_document.undoStack()->push(new AssignBoneType(m_document, joint, std::nullopt));
    else
        m_document.undoStack()->push(new AssignBoneType(m_document, joint, static_cast<HumanBone>(typeIndex)));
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
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case ConfidenceColumn: return tr("The mapper's confidence, 0 to 1 (amber below %1)").arg(kLowMappingConfidence);
        case ByHandColumn: return tr("Who set the type: the artist (hand), the file itself (file) or the mapper");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    // Short labels: the headers must not take the room the bone names need.
    switch (section) {
    case NameColumn: return tr("Bone");
    case TypeColumn: return tr("Type");
    case ConfidenceColumn: return tr("Conf.");
    case ByHandColumn: return tr("Set");
    default: return {};
    }
}

QString BoneMappingModel::declarationName() const
{
    const OpenedCharacterPtr& opened = m_document.opened();
    return QLatin1String(toString(opened ? opened->declaredMapping.by : MappingDeclaration::None));
}

void BoneMappingModel::jointChanged(int joint)
{
    if (joint < 0 || joint >= static_cast<int>(m_parentJoint.size()))
        return;
    Q_EMIT dataChanged(indexOfJoint(joint, NameColumn), indexOfJoint(joint, ByHandColumn));
}

void BoneMappingModel::allJointsChanged()
{
    // A new character is reviewed before this model resets: its reset refreshes everything.
    if (static_cast<int>(m_parentJoint.size()) != m_document.jointCount())
        return;
    for (int joint = 0; joint < static_cast<int>(m_parentJoint.size()); ++joint)
        jointChanged(joint);
}

} // namespace rigscope::ui
