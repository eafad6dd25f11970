#include "ui/document/character_document.h"

#include "core/common/printable_text.h"

#include <cassert>

namespace rigscope::ui {

CharacterDocument::CharacterDocument(QObject* parent) : QObject(parent)
{
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { Q_EMIT dirtyChanged(!clean); });
}

CharacterDocument::~CharacterDocument()
{
    // The connection would otherwise live until ~QObject, after m_undoStack's destructor has emitted
    // cleanChanged into this half-destroyed document (found by UBSan's vptr check in MainWindow's slot).
    m_undoStack.disconnect(this);
}

Result<void> CharacterDocument::load(const QString& path)
{
    Result<OpenedFile> opened = openCharacterFile(path.toStdString());
    if (!opened.ok()) {
        Error error = opened.error();
        if (error.file.empty())
            error.file = path.toStdString();
        return error;
    }
    adopt(std::move(opened).value(), path);
    return {};
}

void CharacterDocument::setCharacter(Character character, const QString& path, MappingAlgorithm algorithm)
{
    adopt(openCharacter(std::move(character), algorithm), path);
}

void CharacterDocument::adopt(OpenedFile opened, const QString& path)
{
    assert(opened.character);
    // The undo stack refers to the old character's joints: it goes with it.
    m_undoStack.clear();
    m_opened = std::move(opened.character);
    m_mapping = std::move(opened.mapping);
    m_filePath = path;
    m_selectedJoint = -1;
    rebuildJointLookup();
    Q_EMIT characterChanged();
    Q_EMIT selectedJointChanged(-1);
    Q_EMIT dirtyChanged(false);
}

const Character& CharacterDocument::character() const
{
    static const Character none;
    return m_opened ? m_opened->character : none;
}

const Skin* CharacterDocument::mappedSkin() const
{
    const int skin = m_mapping.skin;
    if (skin < 0 || skin >= static_cast<int>(character().skins.size()))
        return nullptr;
    return &character().skins[static_cast<std::size_t>(skin)];
}

int CharacterDocument::nodeOfJoint(int joint) const
{
    const Skin* skin = mappedSkin();
    if (!skin || joint < 0 || joint >= static_cast<int>(skin->joints.size()))
        return -1;
    return skin->joints[static_cast<std::size_t>(joint)];
}

int CharacterDocument::jointOfNode(int node) const
{
    if (node < 0 || node >= static_cast<int>(m_jointOfNode.size()))
        return -1;
    return m_jointOfNode[static_cast<std::size_t>(node)];
}

QString CharacterDocument::jointName(int joint) const
{
    const int node = nodeOfJoint(joint);
    if (node < 0)
        return {};
    return QString::fromStdString(character().nodes[static_cast<std::size_t>(node)].name);
}

QString CharacterDocument::jointLabel(int joint) const
{
    return printableText(jointName(joint));
}

void CharacterDocument::setSelectedJoint(int joint)
{
    if (joint < -1 || joint >= jointCount())
        joint = -1;
    if (joint == m_selectedJoint)
        return;
    m_selectedJoint = joint;
    Q_EMIT selectedJointChanged(joint);
}

void CharacterDocument::setAssignment(int joint, const BoneAssignment& assignment)
{
    assert(joint >= 0 && joint < jointCount());
    m_mapping.bones[static_cast<std::size_t>(joint)] = assignment;
    Q_EMIT assignmentChanged(joint);
}

void CharacterDocument::setMapping(BoneMapping mapping)
{
    assert(mapping.bones.size() == m_mapping.bones.size());
    m_mapping = std::move(mapping);
    Q_EMIT mappingReset();
}

void CharacterDocument::rebuildJointLookup()
{
    m_jointOfNode.assign(character().nodes.size(), -1);
    if (const Skin* skin = mappedSkin()) {
        for (std::size_t j = 0; j < skin->joints.size(); ++j) {
            const int node = skin->joints[j];
            if (node >= 0 && node < static_cast<int>(m_jointOfNode.size()) && m_jointOfNode[std::size_t(node)] < 0)
                m_jointOfNode[static_cast<std::size_t>(node)] = static_cast<int>(j);
        }
    }
}

} // namespace rigscope::ui
