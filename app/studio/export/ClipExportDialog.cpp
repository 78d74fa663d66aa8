#include "app/studio/export/ClipExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSize>
#include <QStandardItemModel>
#include <QVBoxLayout>
#include <algorithm>

namespace twh::studio {

namespace {

constexpr double kDefaultFps = 30.0;
const QSize kSizes[] = {{640, 360}, {1280, 720}, {1920, 1080}};
constexpr int kDefaultSize = 1;

QDoubleSpinBox* secondsBox(const QString& name, double value, double duration, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setDecimals(3);
  box->setRange(0.0, duration);
  box->setSingleStep(0.1);
  box->setSuffix(QStringLiteral(" s"));
  box->setValue(value);
  return box;
}

} // namespace

ClipExportDialog::ClipExportDialog(const ClipExportDefaults& defaults, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Export Clip"));
  auto* form = new QFormLayout;

  from_ = secondsBox(QStringLiteral("from"), defaults.from, defaults.duration, this);
  to_ = secondsBox(QStringLiteral("to"), defaults.to, defaults.duration, this);
  auto* range = new QHBoxLayout;
  range->addWidget(from_);
  range->addWidget(new QLabel(tr("to"), this));
  range->addWidget(to_);
  form->addRow(tr("Range:"), range);

  layout_ = new QComboBox(this);
  layout_->setObjectName(QStringLiteral("layout"));
  layout_->addItem(tr("Single view"), int(exporter::ExportLayout::Single));
  layout_->addItem(tr("Ghost hands of the models over the take"),
                   int(exporter::ExportLayout::Overlay));
  layout_->addItem(tr("Compare grid (captured and three models)"),
                   int(exporter::ExportLayout::Grid));
  layout_->addItem(tr("Compare hands (captured and three models, hand cameras)"),
                   int(exporter::ExportLayout::CompareHands));
  if (auto* items = qobject_cast<QStandardItemModel*>(layout_->model())) {
    if (!defaults.overlayModels) items->item(1)->setEnabled(false);
    if (!defaults.comparedModels) items->item(3)->setEnabled(false);
  }
  layout_->setCurrentIndex(layout_->findData(int(defaults.layout)));
  form->addRow(tr("Layout:"), layout_);

  camera_ = new QComboBox(this);
  camera_->setObjectName(QStringLiteral("camera"));
  for (render::CameraPreset preset :
       {render::CameraPreset::Front, render::CameraPreset::Side, render::CameraPreset::Top,
        render::CameraPreset::Hands, render::CameraPreset::LeftHand,
        render::CameraPreset::RightHand, render::CameraPreset::Follow})
    camera_->addItem(QString::fromUtf8(render::cameraPresetName(preset).data()), int(preset));
  camera_->setCurrentIndex(camera_->findData(int(defaults.camera)));
  form->addRow(tr("Camera:"), camera_);
  stabilised_ = new QCheckBox(tr("Hand cameras turn with the wrist"), this);
  stabilised_->setObjectName(QStringLiteral("stabilised"));
  stabilised_->setChecked(defaults.stabilised);
  handsInset_ = new QCheckBox(tr("Both hands in a corner of body views"), this);
  handsInset_->setObjectName(QStringLiteral("handsInset"));
  form->addRow(tr("Hands:"), stabilised_);
  form->addRow(QString(), handsInset_);

  size_ = new QComboBox(this);
  size_->setObjectName(QStringLiteral("size"));
  for (const QSize& size : kSizes)
    size_->addItem(QStringLiteral("%1 x %2").arg(size.width()).arg(size.height()), size);
  size_->setCurrentIndex(kDefaultSize);
  form->addRow(tr("Size:"), size_);

  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName(QStringLiteral("fps"));
  fps_->setDecimals(2);
  fps_->setRange(1.0, defaults.takeFps);
  fps_->setValue(std::min(kDefaultFps, defaults.takeFps));
  form->addRow(tr("Frame rate:"), fps_);

  codec_ = new QComboBox(this);
  codec_->setObjectName(QStringLiteral("codec"));
  codec_->addItem(tr("H.264"), int(exporter::VideoCodec::H264));
  codec_->addItem(tr("MPEG-4 part 2"), int(exporter::VideoCodec::Mpeg4));
  form->addRow(tr("Codec:"), codec_);

  annotations_ = new QCheckBox(tr("Burn in the annotation labels"), this);
  annotations_->setObjectName(QStringLiteral("annotations"));
  annotations_->setEnabled(defaults.annotations);
  annotations_->setChecked(defaults.annotations);
  form->addRow(tr("Labels:"), annotations_);

  output_ = new QLineEdit(defaults.output, this);
  output_->setObjectName(QStringLiteral("output"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, &ClipExportDialog::browse);
  auto* output = new QHBoxLayout;
  output->addWidget(output_, 1);
  output->addWidget(browse);
  form->addRow(tr("Output:"), output);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #ff8080"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, &ClipExportDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &ClipExportDialog::reject);

  auto* column = new QVBoxLayout(this);
  column->addLayout(form);
  column->addWidget(message_);
  column->addWidget(buttons);
}

exporter::ExportSettings ClipExportDialog::settings() const {
  exporter::ExportSettings settings;
  settings.from = from_->value();
  settings.to = to_->value();
  settings.layout = exporter::ExportLayout(layout_->currentData().toInt());
  settings.camera = render::CameraPreset(camera_->currentData().toInt());
  settings.cameraOptions.stabilised = stabilised_->isChecked();
  settings.handsInset =
      handsInset_->isChecked() && settings.layout != exporter::ExportLayout::CompareHands;
  const QSize size = size_->currentData().toSize();
  settings.width = size.width();
  settings.height = size.height();
  settings.fps = fps_->value();
  settings.codec = exporter::VideoCodec(codec_->currentData().toInt());
  settings.burnInAnnotations = annotations_->isChecked();
  settings.out = output_->text().trimmed().toStdString();
  return settings;
}

void ClipExportDialog::accept() {
  if (output_->text().trimmed().isEmpty()) {
    message_->setText(tr("Choose the MP4 file to write."));
    return;
  }
  if (from_->value() >= to_->value()) {
    message_->setText(tr("The range must start before it ends."));
    return;
  }
  QDialog::accept();
}

void ClipExportDialog::browse() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export clip"), output_->text(),
                                                    tr("MP4 video (*.mp4)"));
  if (!path.isEmpty())
    output_->setText(path.endsWith(QStringLiteral(".mp4"), Qt::CaseInsensitive)
                         ? path
                         : path + QStringLiteral(".mp4"));
}

} // namespace twh::studio
