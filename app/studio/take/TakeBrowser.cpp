#include "app/studio/take/TakeBrowser.h"

#include "app/studio/timeline/TimeFormat.h"

#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace twh::studio {

namespace {

enum Column { kName, kDuration, kParticipants, kFingers, kAudio, kColumnCount };
constexpr int kTakeRole = Qt::UserRole;            ///< index into scan.takes
constexpr int kParticipantRole = Qt::UserRole + 1; ///< index into participants, -1 for a take

// A dyadic take's row: its participants' words, once each ("yes", "yes/moving").
void joinChildFingers(QTreeWidgetItem* take, int column) {
  QStringList words;
  for (int c = 0; c < take->childCount(); ++c)
    words << take->child(c)->text(column);
  words.removeDuplicates();
  take->setText(column, words.join(QStringLiteral("/")));
}

QString takeAudio(const Take& take) {
  int withAudio = 0;
  for (const TakeParticipant& p : take.participants)
    withAudio += p.wav ? 1 : 0;
  if (withAudio == 0) return QStringLiteral("no");
  return withAudio == int(take.participants.size()) ? QStringLiteral("yes")
                                                    : QStringLiteral("partly");
}

} // namespace

TakeBrowser::TakeBrowser(QWidget* parent)
    : QWidget(parent), folderLabel_(new QLabel(tr("No folder open"), this)),
      tree_(new QTreeWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  folderLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  folderLabel_->setWordWrap(true);
  layout->addWidget(folderLabel_);
  layout->addWidget(tree_);
  tree_->setColumnCount(kColumnCount);
  tree_->setHeaderLabels({tr("Take"), tr("Duration"), tr("People"), tr("Fingers"), tr("Audio")});
  tree_->setRootIsDecorated(true);
  tree_->setUniformRowHeights(true);
  tree_->setAlternatingRowColors(true);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
  for (int c = kDuration; c < kColumnCount; ++c)
    tree_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  connect(tree_, &QTreeWidget::itemActivated, this,
          [this](QTreeWidgetItem* item, int) { activate(item); });
}

void TakeBrowser::setSummary(const FolderSummary& summary) {
  summary_ = summary;
  tree_->clear();
  folderLabel_->setText(QString::fromStdString(summary.folder.string()));
  const TakeScan& scan = summary.scan;
  for (std::size_t t = 0; t < scan.takes.size(); ++t) {
    const Take& take = scan.takes[t];
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(kName, QString::fromStdString(take.name));
    const auto& duration = summary.durations.at(t);
    item->setText(kDuration, duration ? QString::fromStdString(formatTime(*duration)).chopped(4)
                                      : QStringLiteral("?"));
    item->setText(kParticipants, QString::number(take.participants.size()));
    if (take.participants.size() == 1) showFingers(item, take.participants.front());
    item->setText(kAudio, takeAudio(take));
    item->setToolTip(kName, QString::fromStdString(take.participants.front().bvh.string()));
    item->setData(kName, kTakeRole, int(t));
    item->setData(kName, kParticipantRole, -1);
    if (take.participants.size() < 2) continue;
    for (std::size_t p = 0; p < take.participants.size(); ++p) {
      const TakeParticipant& participant = take.participants[p];
      auto* child = new QTreeWidgetItem(item);
      child->setText(kName, QString::fromStdString(participant.role));
      showFingers(child, participant);
      child->setText(kAudio, participant.wav ? QStringLiteral("yes") : QStringLiteral("no"));
      child->setToolTip(kName, QString::fromStdString(participant.bvh.string()));
      child->setData(kName, kTakeRole, int(t));
      child->setData(kName, kParticipantRole, int(p));
    }
    joinChildFingers(item, kFingers);
  }
  unpaired_ = int(scan.unpaired.size());
  if (unpaired_ > 0) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(kName, tr("Unpaired files (%1)").arg(unpaired_));
    item->setData(kName, kTakeRole, -1);
    item->setForeground(kName, palette().color(QPalette::PlaceholderText));
    for (const auto& path : scan.unpaired) {
      auto* child = new QTreeWidgetItem(item);
      child->setText(kName, QString::fromStdString(path.filename().string()));
      child->setToolTip(kName, QString::fromStdString(path.string()));
      child->setData(kName, kTakeRole, -1);
    }
  }
  for (const std::string& warning : scan.warnings) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(kName, QString::fromStdString(warning));
    item->setData(kName, kTakeRole, -1);
  }
}

void TakeBrowser::setCurrent(const std::filesystem::path& bvh, const FingerStatus& fingers) {
  openedFingers_[bvh] = fingers;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    const bool open = (*it)->toolTip(kName) == QString::fromStdString(bvh.string());
    QFont font = (*it)->font(kName);
    font.setBold(open);
    (*it)->setFont(kName, font);
    if (!open) continue;
    tree_->setCurrentItem(*it);
    tree_->scrollToItem(*it);
    const Take& take = summary_.scan.takes.at(std::size_t((*it)->data(kName, kTakeRole).toInt()));
    const int participant = std::max(0, (*it)->data(kName, kParticipantRole).toInt());
    showFingers(*it, take.participants.at(std::size_t(participant)));
    if ((*it)->parent()) joinChildFingers((*it)->parent(), kFingers);
  }
}

void TakeBrowser::showFingers(QTreeWidgetItem* item, const TakeParticipant& participant) const {
  const auto opened = openedFingers_.find(participant.bvh);
  const FingerVerdict verdict = fingerVerdict(
      participant.fingers,
      opened == openedFingers_.end() ? std::nullopt : std::optional<FingerStatus>(opened->second));
  item->setText(kFingers, QString::fromStdString(verdict.word));
  item->setToolTip(kFingers, QString::fromStdString(verdict.sentence));
}

int TakeBrowser::takeRowCount() const {
  return int(summary_.scan.takes.size());
}

TakeFiles participantFiles(const Take& take, std::size_t index) {
  const TakeParticipant& participant = take.participants.at(index);
  TakeFiles files{take.name, participant.bvh,    participant.wav, participant.tsv, {},
                  {},        participant.fingers};
  if (take.participants.size() > 1) files.name += " (" + participant.role + ")";
  if (take.participants.size() == 2) files.partnerBvh = take.participants.at(1 - index).bvh;
  return files;
}

void TakeBrowser::activate(QTreeWidgetItem* item) {
  const int takeIndex = item->data(kName, kTakeRole).toInt();
  if (takeIndex < 0) return;
  const Take& take = summary_.scan.takes.at(std::size_t(takeIndex));
  const int participantIndex = std::max(0, item->data(kName, kParticipantRole).toInt());
  emit openRequested(participantFiles(take, std::size_t(participantIndex)));
}

} // namespace twh::studio
