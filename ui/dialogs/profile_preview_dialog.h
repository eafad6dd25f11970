#pragma once
// The preview shown before a mapping profile is applied: a summary line and one tab per list (applied,
// unmatched entries, conflicts, joints the profile does not cover), with Apply and Cancel.

#include "ui/document/profile_preview.h"

#include <QDialog>

namespace rigscope::ui {

class ProfilePreviewDialog final : public QDialog {
    Q_OBJECT
public:
    explicit ProfilePreviewDialog(const ProfilePreview& preview, QWidget* parent = nullptr);
};

} // namespace rigscope::ui
