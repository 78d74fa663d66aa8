#include "app/studio/window/ShortcutsDialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QVBoxLayout>

namespace twh::studio {

namespace {

// The title of the first menu holding `action`, without its mnemonic.
QString menuOf(const QAction& action) {
  for (QObject* widget : action.associatedObjects())
    if (auto* menu = qobject_cast<QMenu*>(widget)) {
      QString title = menu->title();
      return title.remove(QLatin1Char('&'));
    }
  return QObject::tr("Window");
}

void addMenuActions(const QMenu& menu, QList<QAction*>& out) {
  for (QAction* action : menu.actions()) {
    if (action->menu()) addMenuActions(*action->menu(), out);
    if (!out.contains(action)) out.append(action);
  }
}

} // namespace

QList<QAction*> windowActions(const QMainWindow& window) {
  QList<QAction*> out = window.actions();
  for (QAction* action : window.menuBar()->actions())
    if (action->menu()) addMenuActions(*action->menu(), out);
  return out;
}

std::vector<ShortcutRow> actionShortcutRows(const QList<QAction*>& actions) {
  std::vector<ShortcutRow> rows;
  for (const QAction* action : actions) {
    const QString text = action->text().remove(QLatin1Char('&'));
    for (const QKeySequence& keys : action->shortcuts())
      if (!keys.isEmpty())
        rows.push_back({keys.toString(QKeySequence::NativeText), text, menuOf(*action)});
  }
  return rows;
}

std::vector<ShortcutRow> mouseBindingRows() {
  const QString timeline = QObject::tr("Timeline"), view = QObject::tr("3D view");
  return {
      {QObject::tr("Click"), QObject::tr("Seek"), timeline},
      {QObject::tr("Drag"), QObject::tr("Select a range (the loop range)"), timeline},
      {QObject::tr("Drag on a tier"), QObject::tr("Create, move or resize an interval"), timeline},
      {QObject::tr("Double-click on a tier"), QObject::tr("Set the interval's label"), timeline},
      {QObject::tr("Wheel"), QObject::tr("Scroll the tracks up and down"), timeline},
      {QObject::tr("Shift+Wheel"), QObject::tr("Scroll in time"), timeline},
      {QObject::tr("Ctrl+Wheel"), QObject::tr("Zoom in time about the cursor"), timeline},
      {QObject::tr("Left drag"), QObject::tr("Orbit"), view},
      {QObject::tr("Right or middle drag"), QObject::tr("Pan"), view},
      {QObject::tr("Wheel"), QObject::tr("Zoom"), view},
      {QObject::tr("Hover"), QObject::tr("Name the joint under the cursor"), view},
  };
}

ShortcutsDialog::ShortcutsDialog(const std::vector<ShortcutRow>& rows, QWidget* parent)
    : QDialog(parent), table_(new QTableWidget(int(rows.size()), 3, this)) {
  setWindowTitle(tr("Keyboard Shortcuts"));
  table_->setHorizontalHeaderLabels({tr("Keys"), tr("Does"), tr("Where")});
  for (int r = 0; r < int(rows.size()); ++r) {
    const ShortcutRow& row = rows[std::size_t(r)];
    int column = 0;
    for (const QString& text : {row.keys, row.action, row.area})
      table_->setItem(r, column++, new QTableWidgetItem(text));
  }
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->resizeColumnsToContents();
  table_->setSortingEnabled(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* column = new QVBoxLayout(this);
  column->addWidget(table_);
  column->addWidget(buttons);
  resize(620, 640);
}

} // namespace twh::studio
