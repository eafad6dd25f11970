#pragma once
// A UserInteraction that answers from a script and records what it was asked, so the window's dialogs
// never block a test.

#include "ui/document/user_interaction.h"

#include <QStringList>

namespace rigscope::test {

class FakeUserInteraction final : public ui::UserInteraction {
public:
    ui::UnsavedEditsChoice unsavedAnswer = ui::UnsavedEditsChoice::Cancel;
    QString openAnswer;
    QString saveAnswer;

    QStringList unsavedAsked; // file names
    QStringList errors;       // messages
    QStringList saveTitles;

    ui::UnsavedEditsChoice askUnsavedEdits(const QString& fileName) override
    {
        unsavedAsked << fileName;
        return unsavedAnswer;
    }
    void showError(const QString&, const QString& message) override { errors << message; }
    QString askOpenFileName(const QString&, const QString&, const QString&) override { return openAnswer; }
    QString askSaveFileName(const QString& title, const QString&, const QString&) override
    {
        saveTitles << title;
        return saveAnswer;
    }
};

} // namespace rigscope::test
