#include "render/Layout.h"

#include <catch2/catch.hpp>

using namespace twh::render;

TEST_CASE("layouts split the image into 1, 2 or 4 panes that tile it") {
  CHECK(parseLayout("single") == Layout::Single);
  CHECK(parseLayout("side") == Layout::SideBySide);
  CHECK(parseLayout("grid") == Layout::Grid);
  CHECK_FALSE(parseLayout("overlay"));
  for (Layout layout : {Layout::Single, Layout::SideBySide, Layout::Grid}) {
    const auto panes = layoutPanes(layout, 1280, 720);
    REQUIRE(int(panes.size()) == paneCount(layout));
    for (const Pane& pane : panes) {
      CHECK(pane.x >= 0);
      CHECK(pane.y >= 0);
      CHECK(pane.x + pane.width <= 1280);
      CHECK(pane.y + pane.height <= 720);
    }
  }
  const auto grid = layoutPanes(Layout::Grid, 1280, 720);
  CHECK(grid[0].width == 639);
  CHECK(grid[3].x == 641);
  CHECK(grid[3].y == 361);
  const auto tiny = layoutPanes(Layout::Grid, 1, 1);
  for (const Pane& pane : tiny)
    CHECK(pane.width >= 1);
}
