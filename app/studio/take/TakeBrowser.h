#pragma once

#include "app/studio/take/LoadedTake.h"
#include "app/studio/take/TakeSummary.h"

#include <QWidget>
#include <filesystem>
#include <map>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace twh::studio {

/// The files to open for participant `index` of a scanned take: its BVH, WAV and TSV,
/// named "take (role)" in a dyadic take, whose other participant becomes the partner.
TakeFiles participantFiles(const Take& take, std::size_t index);

/// The takes of an opened folder: one row per take (name, duration, participants, fingers
/// yes/no/unknown, audio yes/no), a child row per participant of a dyadic take, and a row
/// listing the WAV and TSV files no BVH claimed. Double-click opens a take (its first
/// participant) or a participant.
class TakeBrowser : public QWidget {
  Q_OBJECT

public:
  explicit TakeBrowser(QWidget* parent = nullptr);

  void setSummary(const FolderSummary& summary);
  /// The folder listed (empty: none yet).
  const std::filesystem::path& folder() const { return summary_.folder; }
  /// Marks the row of the open BVH in bold and makes it the current, selected row; its
  /// Fingers column then says what the motion's fingers do (`fingers`, as loaded), as the
  /// Inspector does, and keeps saying it while the folder stays listed.
  void setCurrent(const std::filesystem::path& bvh, const FingerStatus& fingers);
  int takeRowCount() const;
  int unpairedCount() const { return unpaired_; }
  const QTreeWidget& tree() const { return *tree_; }

signals:
  void openRequested(const TakeFiles& files);

private:
  void activate(QTreeWidgetItem* item);
  /// The Fingers column and its tooltip of a participant's row.
  void showFingers(QTreeWidgetItem* item, const TakeParticipant& participant) const;

  QLabel* folderLabel_;
  QTreeWidget* tree_;
  FolderSummary summary_;
  /// What the fingers of each BVH opened from this browser do.
  std::map<std::filesystem::path, FingerStatus> openedFingers_;
  int unpaired_ = 0;
};

} // namespace twh::studio
