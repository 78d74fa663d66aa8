#include "render/Layout.h"

#include <algorithm>

namespace twh::render {

std::optional<Layout> parseLayout(std::string_view name) {
  if (name == "single") return Layout::Single;
  if (name == "side") return Layout::SideBySide;
  if (name == "grid") return Layout::Grid;
  return std::nullopt;
}

int paneCount(Layout layout) {
  return layout == Layout::Single ? 1 : layout == Layout::SideBySide ? 2 : 4;
}

std::vector<Pane> layoutPanes(Layout layout, int width, int height, int gap) {
  return gridPanes(layout == Layout::Grid ? 2 : 1, layout == Layout::Single ? 1 : 2, width, height,
                   gap);
}

std::vector<Pane> gridPanes(int rows, int columns, int width, int height, int gap) {
  rows = std::max(rows, 1), columns = std::max(columns, 1);
  const int paneWidth = std::max(1, (width - gap * (columns - 1)) / columns);
  const int paneHeight = std::max(1, (height - gap * (rows - 1)) / rows);
  std::vector<Pane> panes;
  for (int row = 0; row < rows; ++row)
    for (int column = 0; column < columns; ++column)
      panes.push_back(
          {column * (paneWidth + gap), row * (paneHeight + gap), paneWidth, paneHeight});
  return panes;
}

Pane insetPane(const Pane& area) {
  constexpr double kInsetFraction = 0.34;
  const int w = std::max(1, int(area.width * kInsetFraction));
  const int h = std::max(1, int(area.height * kInsetFraction));
  return {area.x + area.width - w, area.y + area.height - h, w, h};
}

} // namespace twh::render
