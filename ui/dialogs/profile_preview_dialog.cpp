#include "ui/dialogs/profile_preview_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

namespace rigscope::ui {

ProfilePreviewDialog::ProfilePreviewDialog(const ProfilePreview& preview, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Apply mapping profile %1").arg(preview.profileName));
    auto* summary = new QLabel(
        tr("%1 entries apply, %2 match no bone, %3 conflicts; %4 bones are not covered and keep their type.%5")
            .arg(preview.applied.size())
            .arg(preview.unmatched.size())
            .arg(preview.conflicts.size())
            .arg(preview.uncovered.size())
            .arg(preview.sameRig ? QString() : tr("\nThe profile was made on a different rig.")),
        this);
    summary->setWordWrap(true);
    auto* tabs = new QTabWidget(this);
    auto addList = [&](const QStringList& lines, const QString& title) {
        auto* list = new QListWidget(tabs);
        list->addItems(lines);
        tabs->addTab(list, tr("%1 (%2)").arg(title, QString::number(lines.size())));
    };
    addList(preview.applied, tr("Applied"));
    addList(preview.unmatched, tr("Unmatched"));
    addList(preview.conflicts, tr("Conflicts"));
    addList(preview.uncovered, tr("Not covered"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Apply | QDialogButtonBox::Cancel, this);
    connect(buttons->button(QDialogButtonBox::Apply), &QPushButton::clicked, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary);
    layout->addWidget(tabs, 1);
    layout->addWidget(buttons);
    resize(520, 420);
}

} // namespace rigscope::ui
