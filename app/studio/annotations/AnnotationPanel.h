#pragma once

#include <QWidget>

class QListWidget;
class QPushButton;
class QUndoView;

namespace twh::studio {

class AnnotationSession;

/// The annotations dock: the tiers (current one selected; a click makes a tier current),
/// buttons to add a tier from a template or empty, rename and remove it, and the undo
/// history (a click on an entry goes back to it).
class AnnotationPanel : public QWidget {
  Q_OBJECT

public:
  explicit AnnotationPanel(AnnotationSession& session, QWidget* parent = nullptr);

  QListWidget& tierList() { return *tiers_; }

  /// Adds an empty tier from the template with this id ("gesture phase"), or an empty
  /// tier without vocabulary for an empty id, named uniquely ("gesture phase 2").
  void addTierFromTemplate(const QString& id);

private:
  void refresh();
  void renameCurrent();

  AnnotationSession& session_;
  QListWidget* tiers_;
  QPushButton* rename_;
  QPushButton* remove_;
  QUndoView* history_;
};

} // namespace twh::studio
