#include "ui/dialogs/vrm_meta_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace rigscope::ui {

VrmMetaDialog::VrmMetaDialog(const VrmMeta& proposed, QWidget* parent, const QString& defaultName)
    : QDialog(parent), m_name(new QLineEdit(this)), m_author(new QLineEdit(this)), m_licenseUrl(new QLineEdit(this))
{
    setWindowTitle(tr("VRM meta"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(
        tr("VRM requires these fields. Leave one empty to keep the model's own VRM meta, or, without one, to use "
           "its default."),
        this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto* form = new QFormLayout;
    m_name->setText(QString::fromStdString(proposed.name));
    m_name->setPlaceholderText(defaultName.isEmpty() ? tr("the model's file name") : defaultName);
    m_author->setText(QString::fromStdString(proposed.author));
    m_author->setPlaceholderText(QStringLiteral("unknown"));
    m_licenseUrl->setText(QString::fromStdString(proposed.licenseUrl));
    m_licenseUrl->setPlaceholderText(QString::fromLatin1(kVrmDefaultLicenseUrl));
    form->addRow(tr("&Name:"), m_name);
    form->addRow(tr("&Author:"), m_author);
    form->addRow(tr("&Licence URL:"), m_licenseUrl);
    layout->addLayout(form);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Write VRM"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

VrmMeta VrmMetaDialog::meta() const
{
    VrmMeta meta;
    meta.name = m_name->text().trimmed().toStdString();
    meta.author = m_author->text().trimmed().toStdString();
    meta.licenseUrl = m_licenseUrl->text().trimmed().toStdString();
    return meta;
}

} // namespace rigscope::ui
