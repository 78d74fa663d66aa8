// A headless editor for test_annotation_session: opens the sidecar given as argv[1] with
// the studio's AnnotationSession and adds one interval every 20 ms on a "gesture phase"
// tier, forever. After each edit it prints "edit N" (N intervals in the document), after
// each autosave "saved N", flushing, so the test knows what the sidecar must hold when it
// kills this process with SIGKILL.
#include "app/studio/annotations/AnnotationSession.h"
#include "core/annotations/TierTemplates.h"

#include <QCoreApplication>
#include <QTimer>
#include <cstdio>

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: annotation_autosave_child SIDECAR.json\n");
    return 2;
  }
  twh::studio::AnnotationSession session;
  const QString message = session.open(argv[1]);
  if (!message.isEmpty()) {
    std::fprintf(stderr, "%s\n", message.toUtf8().constData());
    return 2;
  }
  if (!session.addTier(*twh::tierFromTemplate("gesture phase"))) return 2;
  QObject::connect(&session, &twh::studio::AnnotationSession::saved, [&] {
    std::printf("saved %zu\n", session.document().intervalCount());
    std::fflush(stdout);
  });
  QTimer edits;
  std::int64_t next = 0;
  QObject::connect(&edits, &QTimer::timeout, [&] {
    if (!session.addInterval(0, {next, next + 100, "stroke", {}})) std::abort();
    next += 200;
    std::printf("edit %zu\n", session.document().intervalCount());
    std::fflush(stdout);
  });
  edits.start(20);
  return app.exec();
}
