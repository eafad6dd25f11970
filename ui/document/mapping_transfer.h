#pragma once
// File > Export Mapping As… and File > Import Mapping From…: the document's mapping written in, and read back
// from, every format of core/profile/mapping_formats.h (RigScope profile, VRM 1.0, VRM 0.x, Unity HumanTemplate,
// Godot BoneMap, a glTF copy with boneType extras). The GUI side only: which format the save dialog's file type
// names, the questions (file, VRM meta) through UserInteraction, and the outcome; core's exportMapping writes
// (atomically) and importMappingFile reads, detecting the format by content.
//
// Failures (a VRM refused because a required bone is unmapped, a VRM or extras copy of a VRM whose licence forbids
// modification, which the GUI always refuses, a malformed or unknown file, a write error) are
// shown through UserInteraction::showError as core's one line naming the file and the problem; the mapping is
// never changed by a failure. An import is previewed (UserInteraction::confirmProfileApply) and applied as one
// undoable step (ApplyMappingProfile).

#include "core/profile/mapping_formats.h"

#include <QString>

#include <optional>

namespace rigscope::ui {

class CharacterDocument;
class UserInteraction;

struct TransferOutcome {
    bool done = false; // written / applied
    QString status;    // one line for the status bar (empty when the user cancelled)
};

class MappingTransfer {
public:
    // Both must outlive this object.
    MappingTransfer(CharacterDocument& document, UserInteraction& interaction);

    // Asks for a file and its type among all six formats, then writes it. Success marks the document saved.
    TransferOutcome exportAs();
    // The same with the format fixed (the unsaved-edits guard saves a RigScope profile).
    TransferOutcome exportAs(MappingFormat format);
    // Asks for a file of any format, previews what it would apply and applies it as one undo step.
    TransferOutcome importFrom();

    // The save dialog's file type of a format ("VRM 1.0 (*.vrm)"), and all six joined with ";;", profile first.
    static QString filterOf(MappingFormat format);
    static QString exportFilter();
    // The format a chosen file type names; without one (a dialog that offers no type), the file's suffix decides
    // (.vrm is VRM 1.0, .glb/.gltf the extras copy). nullopt when neither says.
    static std::optional<MappingFormat> formatOf(const QString& selectedFilter, const QString& path);
    // The file's suffix for a format, with its dot (".mapping.json", ".vrm", ".ht", ".tres", ".mapped.glb").
    static QString suffixOf(MappingFormat format, const QString& modelSuffix);

private:
    TransferOutcome write(MappingFormat format, const QString& path);

    CharacterDocument& m_document;
    UserInteraction& m_interaction;
};

} // namespace rigscope::ui
