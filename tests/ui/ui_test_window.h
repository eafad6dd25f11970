#pragma once
// A main window showing the UI test rig as "rig.glb", asking its questions through a FakeUserInteraction
// (returned beside it; the window owns it), and finding a window's action by its text.

#include "tests/ui/fake_user_interaction.h"
#include "tests/ui/ui_test_rig.h"
#include "ui/document/character_document.h"
#include "ui/main_window.h"

#include <QAction>

#include <memory>
#include <utility>

namespace rigscope::test {

inline std::pair<std::unique_ptr<ui::MainWindow>, FakeUserInteraction*> makeWindowWithTestRig()
{
    auto fake = std::make_unique<FakeUserInteraction>();
    FakeUserInteraction* asked = fake.get();
    auto window = std::make_unique<ui::MainWindow>(std::move(fake));
    window->document().setCharacter(makeUiTestRig(), QStringLiteral("rig.glb"));
    return {std::move(window), asked};
}

// The action of `window` (or its children) whose text without '&' markers is `text`, or null.
inline QAction* actionNamed(const QWidget& window, const QString& text)
{
    for (QAction* action : window.findChildren<QAction*>()) {
        QString plain = action->text();
        plain.remove(QLatin1Char('&'));
        if (plain == text)
            return action;
    }
    return nullptr;
}

} // namespace rigscope::test
