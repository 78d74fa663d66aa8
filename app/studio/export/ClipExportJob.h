#pragma once

#include "app/export/ExportSettings.h"
#include "app/studio/take/LoadedTake.h"
#include "app/studio/view/ModelOverlay.h"

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

class QThread;

namespace twh::studio {

/// The export input of a take as the studio holds it: the take's motion and audio, and each
/// model's output spliced into a copy of the take (a model covers only the frames it
/// synthesized; the rest stays as captured), labelled with the model's label, and the
/// annotations to burn in (none: no label burn-in). Motions without data are left out.
exporter::ExportInput exportInputFor(const LoadedTake& take, const std::vector<ModelMotion>& models,
                                     std::optional<AnnotationDocument> annotations);

/// Exports one clip at a time on a thread of its own, which creates its own
/// OffscreenRenderer (the 3D view's context stays with the GUI thread) and runs
/// exporter::exportClip with it. Progress and the end come back as queued signals on the
/// GUI thread; cancel() stops the export before its next frame and leaves no file.
class ClipExportJob : public QObject {
  Q_OBJECT

public:
  explicit ClipExportJob(QObject* parent = nullptr);
  /// Cancels a running export and waits for its thread.
  ~ClipExportJob() override;

  /// Starts exporting `models` (for the overlay and grid layouts) and `annotations` (for
  /// the label burn-in) over the take with `settings`; refused (false) while an export runs.
  bool start(std::shared_ptr<const LoadedTake> take, std::vector<ModelMotion> models,
             std::optional<AnnotationDocument> annotations, exporter::ExportSettings settings);
  bool isRunning() const { return thread_ != nullptr; }
  /// Blocks until the running export's thread ends (the finished signal still comes
  /// through the event loop); for tests and shutdown.
  void waitForFinished();

public slots:
  void cancel();

signals:
  /// Frames rendered so far out of all.
  void progress(int done, int total);
  /// The export ended: `error` is empty when `output` was written; `cancelled` when the
  /// user stopped it (nothing is left at the output then either).
  void finished(const QString& output, const QString& error, bool cancelled);

private:
  /// What the export thread leaves for the GUI thread to report.
  struct Outcome {
    QString error;
    bool cancelled = false;
  };

  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_;
};

} // namespace twh::studio
