// MainWindow: File > Export Clip, the form, the background export and its progress.
#include "app/studio/annotations/AnnotationEditor.h"
#include "app/studio/export/ClipExportDialog.h"
#include "app/studio/models/ModelsPanel.h"
#include "app/studio/timeline/TimelineView.h"
#include "app/studio/view/SceneWidget.h"
#include "app/studio/window/MainWindow.h"

#include <QDir>
#include <QFileInfo>
#include <QProgressDialog>
#include <QStatusBar>

namespace twh::studio {

namespace {

// The models a layout shows: the ghosts of the overlay, the compared models of the compare
// layouts (those with a result), none for a single view; at most exporter::kMaxModels.
std::vector<ModelMotion> exportedModels(exporter::ExportLayout layout, const ModelsPanel& models) {
  std::vector<ModelMotion> out;
  if (layout == exporter::ExportLayout::Overlay) out = models.ghosts();
  if (layout == exporter::ExportLayout::Grid || layout == exporter::ExportLayout::CompareHands) {
    const std::vector<ModelMotion> panes = models.comparePanes();
    for (std::size_t i = 1; i < panes.size(); ++i)
      if (panes[i].motion) out.push_back(panes[i]);
  }
  if (out.size() > exporter::kMaxModels) out.resize(exporter::kMaxModels);
  return out;
}

} // namespace

void MainWindow::showExportDialog() {
  if (!take_) {
    showError(tr("Export Clip"), tr("Open a take before exporting a clip."));
    return;
  }
  if (clipExport_.isRunning()) {
    statusBar()->showMessage(tr("An export is running already"), 5000);
    return;
  }
  ClipExportDefaults defaults;
  defaults.duration = take_->motion.durationSeconds();
  defaults.takeFps = take_->motion.fps();
  const bool selected = timeline_->hasSelection();
  defaults.from = selected ? std::min(timeline_->selectionStart(), defaults.duration) : 0.0;
  defaults.to =
      selected ? std::min(timeline_->selectionEnd(), defaults.duration) : defaults.duration;
  defaults.overlayModels = !models_->ghosts().empty();
  defaults.annotations = !annotations_->session().document().tiers().empty();
  defaults.comparedModels = !exportedModels(exporter::ExportLayout::Grid, *models_).empty();
  const bool comparingHands = compareMode() && defaults.comparedModels &&
                              viewport_->compareLayout() != CompareLayout::Bodies;
  defaults.layout = comparingHands           ? exporter::ExportLayout::CompareHands
                    : compareMode()          ? exporter::ExportLayout::Grid
                    : defaults.overlayModels ? exporter::ExportLayout::Overlay
                                             : exporter::ExportLayout::Single;
  defaults.stabilised = viewport_->stabilised();
  defaults.camera = viewport_->preset();
  const QFileInfo bvh(QString::fromStdString(take_->files.bvh.string()));
  defaults.output = bvh.dir().filePath(QStringLiteral("%1_%2-%3s.mp4")
                                           .arg(bvh.completeBaseName())
                                           .arg(defaults.from, 0, 'f', 1)
                                           .arg(defaults.to, 0, 'f', 1));
  auto* dialog = new ClipExportDialog(defaults, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this,
          [this, dialog] { startClipExport(dialog->settings()); });
  dialog->open();
}

void MainWindow::startClipExport(const exporter::ExportSettings& settings) {
  std::optional<AnnotationDocument> annotations;
  if (settings.burnInAnnotations) annotations = annotations_->session().document();
  if (!take_ || !clipExport_.start(take_, exportedModels(settings.layout, *models_),
                                   std::move(annotations), settings))
    return;
  const QString name = QFileInfo(QString::fromStdString(settings.out.string())).fileName();
  exportProgress_ =
      new QProgressDialog(tr("Exporting %1...").arg(name), tr("Cancel"), 0, 100, this);
  exportProgress_->setWindowTitle(tr("Export Clip"));
  exportProgress_->setWindowModality(Qt::WindowModal);
  exportProgress_->setAutoReset(false);
  exportProgress_->setAutoClose(false);
  exportProgress_->setMinimumDuration(0);
  exportProgress_->setValue(0);
  connect(exportProgress_, &QProgressDialog::canceled, &clipExport_, &ClipExportJob::cancel);
  statusBar()->showMessage(tr("Exporting %1").arg(name));
}

void MainWindow::clipExportFinished(const QString& output, const QString& error, bool cancelled) {
  if (exportProgress_) {
    exportProgress_->disconnect(&clipExport_);
    exportProgress_->deleteLater();
    exportProgress_ = nullptr;
  }
  if (cancelled)
    statusBar()->showMessage(tr("Export cancelled; nothing was written"), 8000);
  else if (!error.isEmpty())
    showError(tr("Export failed"), tr("The clip could not be exported: %1").arg(error));
  else
    statusBar()->showMessage(tr("Exported %1").arg(output), 8000);
}

} // namespace twh::studio
