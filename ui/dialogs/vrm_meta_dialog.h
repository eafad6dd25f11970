#pragma once
// The VRM meta fields asked before a VRM copy is written (File > Export Mapping As…, VRM 1.0 or 0.x): name,
// author and licence URL. A field left empty takes core's documented default (the model's file name, "unknown",
// kVrmDefaultLicenseUrl), which the field shows as its placeholder; writeVrm reports each default as a finding.

#include "core/profile/vrm_humanoid.h"

#include <QDialog>

class QLineEdit;

namespace rigscope::ui {

class VrmMetaDialog final : public QDialog {
    Q_OBJECT
public:
    // `proposed` fills the fields; its empty name shows `defaultName` as the placeholder.
    explicit VrmMetaDialog(const VrmMeta& proposed, QWidget* parent = nullptr, const QString& defaultName = QString());
    // The fields as typed, trimmed (empty: the default).
    VrmMeta meta() const;

private:
    QLineEdit* m_name;
    QLineEdit* m_author;
    QLineEdit* m_licenseUrl;
};

} // namespace rigscope::ui
