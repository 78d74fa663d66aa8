// A damaged settings file (twh-studio's QSettings ini) never stops the studio: it starts with
// the default layout and says so in the status bar; a first start (no file) says nothing.
#include "tests/studio/StudioTestApp.h"

#include <QDockWidget>
#include <QFile>
#include <QStatusBar>
#include <catch2/catch.hpp>

using namespace twh::studio;
using twh::studio::test::TempDir;

namespace {

const QString kComplaint = QStringLiteral("The settings file could not be read; defaults are used");

void writeSettings(const StudioEnvironment& environment, const QByteArray& bytes) {
  QFile file(environment.settingsFile);
  REQUIRE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  REQUIRE(file.write(bytes) == bytes.size());
}

} // namespace

TEST_CASE("a damaged settings file gives the default layout and a status bar message", "[window]") {
  test::studioApp();
  TempDir dir("settings-corruption");
  const StudioEnvironment environment = test::environmentIn(dir);
  {
    MainWindow first(environment);
    first.show();
    CHECK(first.statusBar()->currentMessage().isEmpty());
    first.close();
  }
  QFile saved(environment.settingsFile);
  REQUIRE(saved.open(QIODevice::ReadOnly));
  const QByteArray good = saved.readAll();
  saved.close();
  REQUIRE(good.contains("version=1"));

  const std::pair<const char*, QByteArray> cases[] = {
      {"binary junk", QByteArray("\x7f"
                                 "ELF\x02\x01\x01\0\0\0\xff\xfe\x00junk",
                                 18)},
      {"ini-shaped garbage",
       "[window\x01\xff]\ngeometry=@ByteArray(\\x00garbage\nstate=[[[\nrecentFiles=7\n"},
      {"another version", "version=99\n"},
      {"cut in half", good.left(good.size() / 2)},
  };
  for (const auto& [what, bytes] : cases) {
    INFO(what);
    writeSettings(environment, bytes);
    MainWindow window(environment);
    window.show();
    CHECK(window.statusBar()->currentMessage() == kComplaint);
    CHECK_FALSE(window.restoredLayout());
    CHECK(window.findChild<QDockWidget*>("timelineDock")->isVisible());
    window.close();
  }
}
