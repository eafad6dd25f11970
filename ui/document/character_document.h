#pragma once
// The open character: the file opened once (core OpenedCharacter: the parsed glTF document, the rig model
// and its evaluation data, shared immutably with the panels and the worker threads), its current bone
// mapping, the undo stack of the user's edits and the selected joint. Panels and the viewport read the
// core data in place and listen to the change signals; nothing re-reads the file or copies the character.
// Only undo commands mutate the mapping (through setAssignment / setMapping), so every edit is undoable.
// Opening a file off the GUI thread is DocumentLoader's; adopt() takes its result.
//
// Dirty means "the mapping was edited since the file was opened or the mapping last saved" and follows the
// undo stack's clean state, so undoing back to the saved state clears it.

#include "core/common/result.h"
#include "core/mapping/bone_mapping.h"
#include "core/rig/character.h"
#include "core/session/opened_character.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace rigscope::ui {

class CharacterDocument : public QObject {
    Q_OBJECT
public:
    explicit CharacterDocument(QObject* parent = nullptr);
    // Emits nothing: the undo stack's last cleanChanged (QUndoStack clears itself when destroyed) would
    // otherwise reach dirtyChanged's receivers while their owner (e.g. MainWindow) is being destroyed.
    ~CharacterDocument() override;

    // Opens `path` on the calling thread (tests, the command line); the GUI opens through DocumentLoader.
    // On success the character, a fresh smart mapping and an empty undo stack replace the current ones and
    // characterChanged() is emitted; on failure nothing changes and the core Error (naming the file and the
    // place) is returned.
    Result<void> load(const QString& path);
    // Replaces the character with one built in memory (tests, generated rigs) and maps it with `algorithm`.
    void setCharacter(Character character, const QString& path, MappingAlgorithm algorithm = MappingAlgorithm::Smart);
    // Replaces the character with an opened file (DocumentLoader's result), as load() does on success.
    void adopt(OpenedFile opened, const QString& path);

    bool hasCharacter() const { return m_opened != nullptr; }
    const Character& character() const;
    // The opened file (document, character, evaluation data), or null: shared with workers by pointer.
    const OpenedCharacterPtr& opened() const { return m_opened; }
    const BoneMapping& mapping() const { return m_mapping; }
    // The skin the mapping is about, or nullptr when the character has none.
    const Skin* mappedSkin() const;
    // Number of joints of the mapped skin (rows of the mapping).
    int jointCount() const { return static_cast<int>(m_mapping.bones.size()); }
    // Node index of joint `joint` of the mapped skin, or -1.
    int nodeOfJoint(int joint) const;
    // Joint index (into the mapped skin) of node `node`, or -1 when the node is not one of its joints.
    int jointOfNode(int node) const;
    // The joint's node name as the file has it (identity: matching, reloading).
    QString jointName(int joint) const;
    // The same name as a person sees it in tables, tooltips, menus and undo texts: control and bidirectional
    // characters escaped (core/common/printable_text.h).
    QString jointLabel(int joint) const;

    QString filePath() const { return m_filePath; }
    QUndoStack* undoStack() { return &m_undoStack; }
    bool isDirty() const { return !m_undoStack.isClean(); }
    // The mapping was saved (profile exported or extras written): the current state becomes clean.
    void markSaved() { m_undoStack.setClean(); }

    int selectedJoint() const { return m_selectedJoint; }
    void setSelectedJoint(int joint); // -1 clears; emits selectedJointChanged when it changes

    // For undo commands only. Emit assignmentChanged(joint) / mappingReset().
    void setAssignment(int joint, const BoneAssignment& assignment);
    void setMapping(BoneMapping mapping);

Q_SIGNALS:
    void characterChanged();           // a new character (and mapping) replaced the old one
    void assignmentChanged(int joint); // one bone's assignment changed
    void mappingReset();               // the whole mapping was replaced (re-map, profile)
    void selectedJointChanged(int joint);
    void dirtyChanged(bool dirty);

private:
    void rebuildJointLookup();

    OpenedCharacterPtr m_opened;
    BoneMapping m_mapping;
    QString m_filePath;
    QUndoStack m_undoStack;
    int m_selectedJoint = -1;
    std::vector<int> m_jointOfNode; // node index -> joint index of the mapped skin, -1 when none
};

} // namespace rigscope::ui
