#pragma once

#include <QDialog>
#include <QList>
#include <QString>
#include <vector>

class QAction;
class QMainWindow;
class QTableWidget;

namespace twh::studio {

/// One line of the shortcuts help: the keys (or mouse gesture), what they do and where.
struct ShortcutRow {
  QString keys;
  QString action;
  QString area;
};

/// The window's own actions and every action of its menus (submenus included), each once.
QList<QAction*> windowActions(const QMainWindow& window);
/// A row per shortcut of each action (an action with two shortcuts gives two rows), in the
/// actions' order, with the menu each action sits in as the area ("Window" for actions only
/// on the window); actions without a shortcut are left out.
std::vector<ShortcutRow> actionShortcutRows(const QList<QAction*>& actions);
/// The mouse and wheel bindings of the timeline and the 3D view (they have no QAction).
std::vector<ShortcutRow> mouseBindingRows();

/// Help > Keyboard Shortcuts: a table of `rows`.
class ShortcutsDialog : public QDialog {
  Q_OBJECT

public:
  ShortcutsDialog(const std::vector<ShortcutRow>& rows, QWidget* parent = nullptr);
  const QTableWidget& table() const { return *table_; }

private:
  QTableWidget* table_;
};

} // namespace twh::studio
