#pragma once

#include "app/studio/take/LoadedTake.h"

#include <QWidget>
#include <cstdint>
#include <memory>

class QFormLayout;
class QLabel;
class QTreeWidget;

namespace twh::studio {

/// Facts about the open take (files, frames, rate, length, joints, channels, fingers,
/// audio, features, transcript, reader warnings) and its joint hierarchy, with each
/// joint's channel values at the current frame.
class InspectorPanel : public QWidget {
  Q_OBJECT

public:
  explicit InspectorPanel(QWidget* parent = nullptr);

  void setTake(std::shared_ptr<const LoadedTake> take);
  /// The value of a fact by its label ("Frames"), for tests; empty if absent.
  QString fact(const QString& label) const;
  int jointRowCount() const;
  /// The Role column of the joint row named `joint` (empty when there is none).
  QString jointRole(const QString& joint) const;

public slots:
  void setFrame(std::int64_t frame);

private:
  void addFact(const QString& label, const QString& value);

  std::shared_ptr<const LoadedTake> take_;
  QFormLayout* facts_;
  QTreeWidget* joints_;
  std::int64_t frame_ = -1;
};

} // namespace twh::studio
