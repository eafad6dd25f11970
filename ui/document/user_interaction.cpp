#include "ui/document/user_interaction.h"

#include "ui/dialogs/profile_preview_dialog.h"
#include "ui/dialogs/vrm_meta_dialog.h"

#include <QDesktopServices>
#include <QUrl>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

namespace rigscope::ui {

UnsavedEditsChoice DialogUserInteraction::askUnsavedEdits(const QString& fileName)
{
    QMessageBox box(QMessageBox::Warning, QObject::tr("Unsaved bone mapping"),
                    QObject::tr("The bone mapping of %1 was edited.").arg(QFileInfo(fileName).fileName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_parent);
    box.setInformativeText(QObject::tr("Save exports the mapping as a profile (.json) you can apply again later."));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save: return UnsavedEditsChoice::Save;
    case QMessageBox::Discard: return UnsavedEditsChoice::Discard;
    default: return UnsavedEditsChoice::Cancel;
    }
}

void DialogUserInteraction::showError(const QString& title, const QString& message)
{
    QMessageBox::warning(m_parent, title, message);
}

QString DialogUserInteraction::askOpenFileName(const QString& title, const QString& directory, const QString& filter)
{
    return QFileDialog::getOpenFileName(m_parent, title, directory, filter);
}

QString DialogUserInteraction::askSaveFileName(const QString& title, const QString& suggestion, const QString& filter)
{
    return QFileDialog::getSaveFileName(m_parent, title, suggestion, filter);
}

bool DialogUserInteraction::confirmProfileApply(const ProfilePreview& preview)
{
    ProfilePreviewDialog dialog(preview, m_parent);
    return dialog.exec() == QDialog::Accepted;
}

void DialogUserInteraction::showMessage(const QString& title, const QString& message)
{
    QMessageBox::information(m_parent, title, message);
}

bool DialogUserInteraction::openLocalFile(const QString& path)
{
    return QDesktopServices::openUrl(QUrl::fromLocalFile(path));
}

QString DialogUserInteraction::askSaveFileNameAndType(const QString& title, const QString& suggestion,
                                                      const QString& filter, QString* selectedFilter)
{
    return QFileDialog::getSaveFileName(m_parent, title, suggestion, filter, selectedFilter);
}

std::optional<VrmMeta> DialogUserInteraction::askVrmMeta(const VrmMeta& proposed)
{
    VrmMetaDialog dialog(proposed, m_parent);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    return dialog.meta();
}

} // namespace rigscope::ui
