#pragma once

#include <QDialog>
#include <QList>
#include <QString>
#include <vector>

class QAction;
class QMainWindow;
class QTableWidget;

namespace twh::studio {

/// What a shortcut is for, in the order the help lists them.
enum class ShortcutTask { Playback, View, Annotation, Files, Help };

/// One line of the shortcuts help: the keys (or mouse gesture), what they do, where (the
/// menu, or the part of the window a mouse gesture works in) and the task it serves.
struct ShortcutRow {
  QString keys;
  QString action;
  QString area;
  ShortcutTask task = ShortcutTask::Help;
};

/// The window's own actions and every action of its menus (submenus included), each once.
QList<QAction*> windowActions(const QMainWindow& window);
/// A row per shortcut of each action (an action with two shortcuts gives two rows), in the
/// actions' order, with the menu each action sits in as the area ("Window" for actions only
/// on the window) and the task of its top-level menu (Edit's are annotation, the window's
/// own playback); actions without a shortcut are left out.
std::vector<ShortcutRow> actionShortcutRows(const QList<QAction*>& actions);
/// The mouse and wheel bindings of the timeline and the 3D view (they have no QAction).
std::vector<ShortcutRow> mouseBindingRows();

/// Help > Keyboard Shortcuts: `rows` grouped by task (playback, view, annotation, files,
/// help), each group under a heading, keys and mouse together, in the order given within it.
class ShortcutsDialog : public QDialog {
  Q_OBJECT

public:
  ShortcutsDialog(const std::vector<ShortcutRow>& rows, QWidget* parent = nullptr);
  const QTableWidget& table() const { return *table_; }

private:
  QTableWidget* table_;
};

} // namespace twh::studio
