#pragma once
// A UserInteraction that answers from a script and records what it was asked, so the window's dialogs
// never block a test.

#include "ui/document/profile_preview.h"
#include "ui/document/user_interaction.h"

#include <optional>
#include <vector>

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
    bool applyProfileAnswer = true;
    std::vector<ui::ProfilePreview> previews;         // what confirmProfileApply was shown
    QStringList messages;                             // showMessage texts
    QStringList opened;                               // openLocalFile paths
    bool openFileAnswer = true;                       // what openLocalFile returns
    QString saveTypeAnswer;                           // the file type askSaveFileNameAndType picks (empty: none)
    QStringList saveFilters;                          // the file types it offered
    std::optional<VrmMeta> vrmMetaAnswer = VrmMeta{}; // what askVrmMeta returns (nullopt: cancelled)
    int vrmMetaAsked = 0;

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
    bool confirmProfileApply(const ui::ProfilePreview& preview) override
    {
        previews.push_back(preview);
        return applyProfileAnswer;
    }
    void showMessage(const QString&, const QString& message) override { messages << message; }
    bool openLocalFile(const QString& path) override
    {
        opened << path;
        return openFileAnswer;
    }
    QString askSaveFileNameAndType(const QString& title, const QString& suggestion, const QString& filter,
                                   QString* selectedFilter) override
    {
        saveFilters << filter;
        if (!saveTypeAnswer.isEmpty() && selectedFilter)
            *selectedFilter = saveTypeAnswer;
        return askSaveFileName(title, suggestion, filter);
    }
    std::optional<VrmMeta> askVrmMeta(const VrmMeta&) override
    {
        ++vrmMetaAsked;
        return vrmMetaAnswer;
    }
};

} // namespace rigscope::test
