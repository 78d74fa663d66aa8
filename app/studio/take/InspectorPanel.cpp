#include "app/studio/take/InspectorPanel.h"

#include "app/studio/take/TakeSummary.h"
#include "app/studio/timeline/TimeFormat.h"

#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace twh::studio {

namespace {

/// "finger: thumb 2, left", "upper_arm, right", "pelvis" and "(from name)" / "(from file)"
/// where the chain did not decide it.
QString roleText(const JointRoleInfo& info) {
  QString text = QString::fromUtf8(roleName(info.role).data());
  if (info.role == JointRole::Finger)
    text += QStringLiteral(": %1 %2")
                .arg(QString::fromUtf8(fingerName(info.finger).data()))
                .arg(info.segment);
  if (info.side != BodySide::Center)
    text += QStringLiteral(", ") + QString::fromUtf8(sideName(info.side).data());
  if (info.source != RoleSource::Chain)
    text += QStringLiteral(" (from %1)").arg(QString::fromUtf8(sourceName(info.source).data()));
  return text;
}

} // namespace

InspectorPanel::InspectorPanel(QWidget* parent)
    : QWidget(parent), facts_(new QFormLayout), joints_(new QTreeWidget) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  auto* factsBox = new QWidget;
  factsBox->setLayout(facts_);
  facts_->setLabelAlignment(Qt::AlignRight);
  facts_->setContentsMargins(2, 2, 2, 2);
  splitter->addWidget(factsBox);
  splitter->addWidget(joints_);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter);
  joints_->setColumnCount(3);
  joints_->setHeaderLabels({tr("Joint"), tr("Role"), tr("Channels at frame")});
  joints_->setUniformRowHeights(true);
  joints_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
}

void InspectorPanel::addFact(const QString& label, const QString& value) {
  auto* text = new QLabel(value);
  text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  text->setWordWrap(true);
  facts_->addRow(label, text);
}

QString InspectorPanel::fact(const QString& label) const {
  for (int row = 0; row < facts_->rowCount(); ++row) {
    auto* name = qobject_cast<QLabel*>(facts_->itemAt(row, QFormLayout::LabelRole)->widget());
    auto* value = qobject_cast<QLabel*>(facts_->itemAt(row, QFormLayout::FieldRole)->widget());
    if (name && value && name->text() == label) return value->text();
  }
  return {};
}

int InspectorPanel::jointRowCount() const {
  int rows = 0;
  for (QTreeWidgetItemIterator it(joints_); *it; ++it)
    ++rows;
  return rows;
}

QString InspectorPanel::jointRole(const QString& joint) const {
  for (QTreeWidgetItemIterator it(joints_); *it; ++it)
    if ((*it)->text(0) == joint) return (*it)->text(1);
  return {};
}

void InspectorPanel::setTake(std::shared_ptr<const LoadedTake> take) {
  take_ = std::move(take);
  while (facts_->rowCount() > 0)
    facts_->removeRow(0);
  joints_->clear();
  frame_ = -1;
  if (!take_) return;

  const Motion& motion = take_->motion;
  const Skeleton& skeleton = motion.skeleton;
  addFact(tr("Take"), QString::fromStdString(take_->files.name));
  addFact(tr("Motion"), QString::fromStdString(take_->files.bvh.filename().string()));
  addFact(tr("Frames"), QString::number(motion.frameCount));
  addFact(tr("Frame rate"), tr("%1 fps").arg(motion.fps(), 0, 'g', 6));
  addFact(tr("Duration"), QString::fromStdString(formatTime(motion.durationSeconds())));
  addFact(tr("Joints"), QString::number(skeleton.jointCount()));
  addFact(tr("Channels"), QString::number(skeleton.channelCount));
  addFact(tr("Fingers"), QString::fromStdString(
                             fingerVerdict(take_->files.namedFingers, take_->fingers).sentence));
  std::string lacks;
  for (const std::string& part : take_->roles.missingParts())
    lacks += (lacks.empty() ? "" : ", ") + part;
  if (!lacks.empty()) addFact(tr("Skeleton lacks"), QString::fromStdString(lacks));
  if (take_->audio) {
    addFact(tr("Audio"), QString::fromStdString(take_->files.wav->filename().string()));
    addFact(tr("Sample rate"), tr("%1 Hz, %2 channel(s) in file")
                                   .arg(take_->audio->sampleRate)
                                   .arg(take_->audio->sourceChannels));
    addFact(tr("Audio length"),
            QString::fromStdString(formatTime(take_->audio->durationSeconds())));
  } else {
    addFact(tr("Audio"), tr("none"));
  }
  if (take_->features) addFact(tr("Feature frames"), QString::number(take_->features->size()));
  if (take_->files.tsv) addFact(tr("Words"), QString::number(take_->words.size()));
  for (const std::string& warning : take_->warnings)
    addFact(tr("Warning"), QString::fromStdString(warning));

  std::vector<QTreeWidgetItem*> items(skeleton.jointCount(), nullptr);
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.parents[j];
    auto* item =
        parent < 0 ? new QTreeWidgetItem(joints_) : new QTreeWidgetItem(items[std::size_t(parent)]);
    item->setText(0, QString::fromStdString(skeleton.names[j]));
    item->setText(1, roleText(take_->roles.joints[j]));
    items[j] = item;
  }
  joints_->expandToDepth(3);
  setFrame(0);
}

void InspectorPanel::setFrame(std::int64_t frame) {
  if (!take_ || take_->motion.frameCount == 0 || frame == frame_ || !isVisible()) return;
  frame_ = std::clamp<std::int64_t>(frame, 0, std::int64_t(take_->motion.frameCount) - 1);
  const Motion& motion = take_->motion;
  const auto values = motion.frame(std::size_t(frame_));
  std::size_t joint = 0;
  for (QTreeWidgetItemIterator it(joints_); *it; ++it, ++joint) {
    const JointChannels& channels = motion.skeleton.channels[joint];
    QString text;
    for (std::uint8_t c = 0; c < channels.count; ++c) {
      const char axis = char('X' + channelAxis(channels.types[c]));
      text += QStringLiteral("%1%2 %3  ")
                  .arg(isRotation(channels.types[c]) ? "r" : "p")
                  .arg(axis)
                  .arg(values[channels.first + c], 0, 'f', 2);
    }
    (*it)->setText(2, text.trimmed());
  }
}

} // namespace twh::studio
