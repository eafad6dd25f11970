#pragma once
// The questions the application asks the user (unsaved edits, errors, file names), behind an interface
// so that tests can answer them without a blocking modal dialog. DialogUserInteraction is the real one.

#include "core/profile/vrm_humanoid.h"

#include <QString>

#include <optional>

class QWidget;

namespace rigscope::ui {

struct ProfilePreview;

enum class UnsavedEditsChoice { Save, Discard, Cancel };

class UserInteraction {
public:
    virtual ~UserInteraction() = default;

    // The mapping of `fileName` was edited and is about to be dropped (quit, open another file).
    virtual UnsavedEditsChoice askUnsavedEdits(const QString& fileName) = 0;
    // One clear line that names the file; the caller has already kept the user's work.
    virtual void showError(const QString& title, const QString& message) = 0;
    // An existing file to read; empty when the user cancelled.
    virtual QString askOpenFileName(const QString& title, const QString& directory, const QString& filter) = 0;
    // A file to write; empty when the user cancelled.
    virtual QString askSaveFileName(const QString& title, const QString& suggestion, const QString& filter) = 0;
    // Shows what applying a profile would do (applied, unmatched, conflicts, joints it does not cover);
    // true applies it (as one undoable step), false leaves the mapping untouched.
    virtual bool confirmProfileApply(const ProfilePreview& preview) = 0;
    // Shows `message` (not an error: e.g. a document that is not installed).
    virtual void showMessage(const QString& title, const QString& message) = 0;
    // Opens a local file with the desktop's viewer (the user guide); false when nothing could open it.
    virtual bool openLocalFile(const QString& path) = 0;
    // A file to write and the file type chosen among `filter`'s (";;"-separated) into `selectedFilter` (left as it
    // came when the dialog has no choice of its own); empty when the user cancelled. By default askSaveFileName.
    virtual QString askSaveFileNameAndType(const QString& title, const QString& suggestion, const QString& filter,
                                           QString* selectedFilter)
    {
        (void)selectedFilter;
        return askSaveFileName(title, suggestion, filter);
    }
    // The VRM meta fields to write (`proposed` holds the defaults the fields show); nullopt when the user cancelled.
    // By default `proposed` as it is.
    virtual std::optional<VrmMeta> askVrmMeta(const VrmMeta& proposed) { return proposed; }
};

// QMessageBox / QFileDialog, parented to `parent` (which must outlive this object).
class DialogUserInteraction final : public UserInteraction {
public:
    explicit DialogUserInteraction(QWidget* parent) : m_parent(parent) {}

    UnsavedEditsChoice askUnsavedEdits(const QString& fileName) override;
    void showError(const QString& title, const QString& message) override;
    QString askOpenFileName(const QString& title, const QString& directory, const QString& filter) override;
    QString askSaveFileName(const QString& title, const QString& suggestion, const QString& filter) override;
    bool confirmProfileApply(const ProfilePreview& preview) override;
    void showMessage(const QString& title, const QString& message) override;
    bool openLocalFile(const QString& path) override;
    QString askSaveFileNameAndType(const QString& title, const QString& suggestion, const QString& filter,
                                   QString* selectedFilter) override;
    std::optional<VrmMeta> askVrmMeta(const VrmMeta& proposed) override;

private:
    QWidget* m_parent;
};

} // namespace rigscope::ui
