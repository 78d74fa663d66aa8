#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace twh::render {

/// How an image is split into views: one, two side by side, or a 2x2 grid.
enum class Layout { Single, SideBySide, Grid };

/// "single", "side" (two side by side), "grid" (2x2); nullopt for anything else.
std::optional<Layout> parseLayout(std::string_view name);
/// 1, 2 or 4.
int paneCount(Layout layout);

/// A pane in image pixels, origin at the top left.
struct Pane {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// The panes of a width x height image, left to right then top to bottom, separated by
/// `gap` pixels; every pane is at least 1x1.
std::vector<Pane> layoutPanes(Layout layout, int width, int height, int gap = 2);
/// `rows` x `columns` equal panes of a width x height image, the same way.
std::vector<Pane> gridPanes(int rows, int columns, int width, int height, int gap = 2);
/// The picture-in-picture corner of a pane (bottom right, a third of each side) where the
/// hands inset of a body view goes.
Pane insetPane(const Pane& area);

} // namespace twh::render
