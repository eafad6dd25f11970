#pragma once
// Help > Keyboard Shortcuts: every action of a window that has a shortcut, read from the actions
// themselves (so the list cannot drift from what the keys do), as "action | keys" rows.

#include <QDialog>
#include <QList>
#include <QString>

class QAction;
class QTableWidget;
class QWidget;

namespace rigscope::ui {

struct ShortcutEntry {
    QString action; // the action's text without the '&' mnemonic markers
    QString keys;   // its shortcuts in native text, ", "-separated
};

// The actions of `window` and its children with at least one shortcut, sorted by action text.
QList<ShortcutEntry> collectShortcuts(const QWidget& window);

class ShortcutsDialog final : public QDialog {
    Q_OBJECT
public:
    explicit ShortcutsDialog(const QList<ShortcutEntry>& entries, QWidget* parent = nullptr);

    QTableWidget* table() const { return m_table; }

private:
    QTableWidget* m_table;
};

} // namespace rigscope::ui
