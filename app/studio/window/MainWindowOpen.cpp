// MainWindow: opening takes, folders and the demo, pairing files by hand, drag and drop.
#include "app/studio/take/InspectorPanel.h"
#include "app/studio/take/TakeBrowser.h"
#include "app/studio/window/MainWindow.h"
#include "core/takes/DemoTakeGenerator.h"

#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QStatusBar>
#include <QUrl>
#include <filesystem>
#include <utility>

namespace twh::studio {

namespace {

namespace fs = std::filesystem;

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::equivalent(a, b, error);
}

// The take files of `bvh` as the take scanner pairs them, from a scan of its pairing
// folder. Falls back to the BVH alone.
TakeFiles pairedFiles(const fs::path& bvh) {
  // A file opened alone finds its partner (GENEA's interloctr/bvh/ beside main-agent/bvh/)
  // as a scan of the corpus does.
  const fs::path root = pairingFolder(bvh.parent_path());
  TakeScanLimits limits;
  limits.maxDepth = 3;
  if (auto scan = scanTakes(root.empty() ? fs::path(".") : root, limits)) {
    for (const Take& take : scan->takes)
      for (std::size_t p = 0; p < take.participants.size(); ++p)
        if (sameFile(take.participants[p].bvh, bvh)) {
          TakeFiles files = participantFiles(take, p);
          files.bvh = bvh;
          return files;
        }
  }
  return TakeFiles{bvh.stem().string(), bvh, {}, {}, {}, {}, FingerCapture::Unknown};
}

FolderSummary summarizeFolder(const fs::path& folder, JobControl& control) {
  FolderSummary summary;
  summary.folder = folder;
  auto scan = scanTakes(folder);
  if (!scan) {
    summary.scan.warnings.push_back(scan.error().text());
    return summary;
  }
  summary.scan = std::move(scan.value());
  const std::size_t count = summary.scan.takes.size();
  for (std::size_t t = 0; t < count && !control.cancelled(); ++t) {
    control.setProgress(int(100 * t / std::max<std::size_t>(count, 1)),
                        QObject::tr("Reading take headers"));
    summary.durations.push_back(bvhHeaderDuration(summary.scan.takes[t].participants.front().bvh));
  }
  summary.durations.resize(count);
  return summary;
}

QString suffixOf(const QString& path) {
  return QFileInfo(path).suffix().toLower();
}

} // namespace

void MainWindow::openPaths(const QStringList& paths) {
  QString bvh, audio, transcript;
  for (const QString& path : paths) {
    const QFileInfo info(path);
    const QString suffix = suffixOf(path);
    if (info.isDir())
      openFolder(path);
    else if (!info.exists())
      showError(tr("Cannot open"), tr("%1: no such file or folder").arg(path));
    else if (suffix == QLatin1String("bvh"))
      bvh = bvh.isEmpty() ? path : bvh;
    else if (suffix == QLatin1String("wav") || suffix == QLatin1String("flac") ||
             suffix == QLatin1String("ogg"))
      audio = path;
    else if (suffix == QLatin1String("tsv"))
      transcript = path;
    else
      showError(tr("Cannot open"),
                tr("%1: not a take (expected a .bvh, .wav, .tsv or a folder)").arg(path));
  }
  const auto absolute = [](const QString& path) {
    return fs::absolute(fs::path(path.toStdString()));
  };
  if (!bvh.isEmpty() && audio.isEmpty() && transcript.isEmpty()) {
    openMotionFile(bvh);
  } else if (!bvh.isEmpty()) {
    TakeFiles files{QFileInfo(bvh).completeBaseName().toStdString(),
                    absolute(bvh),
                    {},
                    {},
                    {},
                    {},
                    FingerCapture::Unknown};
    if (!audio.isEmpty()) files.wav = absolute(audio);
    if (!transcript.isEmpty()) files.tsv = absolute(transcript);
    openTake(files);
  } else {
    if (!audio.isEmpty()) pairAudio(audio);
    if (!transcript.isEmpty()) pairTranscript(transcript);
  }
}

void MainWindow::openMotionFile(const QString& path) {
  const fs::path bvh = fs::absolute(fs::path(path.toStdString()));
  auto files = std::make_shared<TakeFiles>();
  auto result = std::make_shared<Result<std::shared_ptr<const LoadedTake>>>(Error{});
  const QString roles = std::exchange(pendingRoles_, QString());
  jobs_.start(
      tr("Opening %1").arg(QFileInfo(path).fileName()),
      [bvh, files, result, roles](JobControl& control) {
        control.setProgress(0, QObject::tr("Pairing files"));
        *files = pairedFiles(bvh);
        if (!roles.isEmpty()) files->roles = fs::path(roles.toStdString());
        *result = loadTake(*files, [&control](int percent, const std::string& stage) {
          control.setProgress(percent, QString::fromStdString(stage));
          return !control.cancelled();
        });
      },
      [this, path, result] {
        if (!result->ok()) {
          showError(tr("Cannot open the take"), QString::fromStdString(result->error().text()));
          return;
        }
        addRecent(QFileInfo(path).absoluteFilePath());
        showTake(result->value());
        // The browser lists the take's folder, as if it had been opened.
        const fs::path folder = pairingFolder(result->value()->files.bvh.parent_path());
        if (!sameFile(browser_->folder(), folder))
          openFolder(QString::fromStdString(folder.string()), false);
      });
}

void MainWindow::openRolesFile(const QString& path) {
  if (!take_) return;
  TakeFiles files = take_->files;
  files.roles = fs::path(path.toStdString());
  openTake(files);
}

void MainWindow::openTake(const TakeFiles& given) {
  TakeFiles files = given;
  if (!files.roles && !pendingRoles_.isEmpty())
    files.roles = fs::path(std::exchange(pendingRoles_, QString()).toStdString());
  auto result = std::make_shared<Result<std::shared_ptr<const LoadedTake>>>(Error{});
  jobs_.start(
      tr("Opening %1").arg(QString::fromStdString(files.name)),
      [files, result](JobControl& control) {
        *result = loadTake(files, [&control](int percent, const std::string& stage) {
          control.setProgress(percent, QString::fromStdString(stage));
          return !control.cancelled();
        });
      },
      [this, files, result] {
        if (!result->ok()) {
          showError(tr("Cannot open the take"), QString::fromStdString(result->error().text()));
          return;
        }
        addRecent(QString::fromStdString(files.bvh.string()));
        showTake(result->value());
      });
}

void MainWindow::openFolder(const QString& path, bool remember) {
  const fs::path folder = fs::absolute(fs::path(path.toStdString()));
  auto summary = std::make_shared<FolderSummary>();
  folderJobs_.start(
      tr("Scanning %1").arg(path),
      [folder, summary](JobControl& control) { *summary = summarizeFolder(folder, control); },
      [this, path, summary, remember] {
        browser_->setSummary(*summary);
        if (take_) browser_->setCurrent(take_->files.bvh, take_->fingers);
        browserDock_->show();
        browserDock_->raise();
        if (remember) addRecent(QFileInfo(path).absoluteFilePath());
        if (!take_ && !jobs_.isRunning() && !summary->scan.takes.empty()) {
          openTake(participantFiles(summary->scan.takes.front(), 0));
        }
        statusBar()->showMessage(tr("%1 takes, %2 unpaired files in %3")
                                     .arg(summary->scan.takes.size())
                                     .arg(summary->scan.unpaired.size())
                                     .arg(path),
                                 8000);
        emit folderOpened();
      });
}

void MainWindow::openDemoTake() {
  const fs::path dir = fs::path(environment_.cacheFolder.toStdString()) / "demo";
  const DemoTakePaths paths = demoTakePaths(dir, 1, true);
  if (fs::exists(paths.bvh) && fs::exists(paths.wav)) {
    openFolder(QString::fromStdString(dir.string()), false);
    openTake(TakeFiles{tr("Demo take").toStdString(), paths.bvh, paths.wav, std::nullopt,
                       std::nullopt, std::nullopt, FingerCapture::Unknown});
    return;
  }
  auto written = std::make_shared<Result<DemoTakePaths>>(Error{});
  jobs_.start(
      tr("Generating the demo take"),
      [dir, written](JobControl& control) {
        control.setProgress(10, QObject::tr("Generating the demo take"));
        std::error_code error;
        fs::create_directories(dir, error);
        if (error) {
          *written = Error{dir.string(), 0, "cannot create the folder: " + error.message()};
          return;
        }
        DemoTakeOptions options;
        options.seconds = 60.0;
        *written = writeDemoTake(dir, options);
      },
      [this, written] {
        if (!written->ok()) {
          showError(tr("Cannot create the demo take"),
                    QString::fromStdString(written->error().text()));
          return;
        }
        openFolder(QString::fromStdString(written->value().bvh.parent_path().string()), false);
        openTake(TakeFiles{tr("Demo take").toStdString(), written->value().bvh,
                           written->value().wav, std::nullopt, std::nullopt, std::nullopt,
                           FingerCapture::Unknown});
      });
}

void MainWindow::pairAudio(const QString& path) {
  if (!take_) {
    showError(tr("No take open"), tr("Open a take before pairing %1 with it").arg(path));
    return;
  }
  TakeFiles files = take_->files;
  files.wav = fs::absolute(fs::path(path.toStdString()));
  openTake(files);
}

void MainWindow::pairTranscript(const QString& path) {
  if (!take_) {
    showError(tr("No take open"), tr("Open a take before pairing %1 with it").arg(path));
    return;
  }
  TakeFiles files = take_->files;
  files.tsv = fs::absolute(fs::path(path.toStdString()));
  openTake(files);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  openPaths(paths);
  event->acceptProposedAction();
}

} // namespace twh::studio
