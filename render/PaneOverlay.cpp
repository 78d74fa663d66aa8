#include "render/PaneOverlay.h"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>
#include <QString>
#include <algorithm>

namespace twh::render {
namespace {

struct LegendEntry {
  QString label;
  QColor colour;
};

std::vector<LegendEntry> legendEntries(const Scene& scene) {
  std::vector<LegendEntry> entries;
  if (!scene.ghosts) return entries;
  for (const SceneCharacter& character : scene.characters) {
    for (const GhostHands& ghost : character.ghosts) {
      const QString label = QString::fromStdString(ghost.label);
      const bool seen = std::any_of(entries.begin(), entries.end(),
                                    [&](const LegendEntry& e) { return e.label == label; });
      if (!seen)
        entries.push_back(
            {label, QColor::fromRgbF(ghost.colour.r, ghost.colour.g, ghost.colour.b)});
    }
  }
  return entries;
}

} // namespace

void paintViewOverlays(QPainter& painter, std::span<const Scene> scenes,
                       std::span<const FrameView> views) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  for (const FrameView& view : views) {
    if (view.scene >= scenes.size()) continue;
    const std::vector<LegendEntry> legend =
        view.legend ? legendEntries(scenes[view.scene]) : std::vector<LegendEntry>{};
    const Pane& pane = view.area;
    QFont font = painter.font();
    font.setPixelSize(std::clamp(pane.height / 28, 11, 22));
    painter.setFont(font);
    const QFontMetrics metrics(font);
    const int pad = metrics.height() / 3;
    const QString label = QString::fromStdString(view.label);
    if (!label.isEmpty()) {
      const QRect box(pane.x + pad, pane.y + pad, metrics.horizontalAdvance(label) + 2 * pad,
                      metrics.height() + pad);
      painter.fillRect(box, QColor(255, 255, 255, 170));
      painter.setPen(QColor(40, 40, 45));
      painter.drawText(box, Qt::AlignCenter, label);
    }
    int y = pane.y + pane.height - pad;
    for (auto it = legend.rbegin(); it != legend.rend(); ++it) {
      const int row = metrics.height() + pad / 2;
      y -= row;
      const int swatch = metrics.height() - 2;
      const QRect box(pane.x + pad, y, swatch + 3 * pad + metrics.horizontalAdvance(it->label),
                      row);
      painter.fillRect(box, QColor(255, 255, 255, 170));
      painter.fillRect(QRect(box.x() + pad, y + (row - swatch) / 2, swatch, swatch), it->colour);
      painter.setPen(QColor(40, 40, 45));
      painter.drawText(QRect(box.x() + 2 * pad + swatch, y, box.width(), row),
                       Qt::AlignVCenter | Qt::AlignLeft, it->label);
    }
  }
  painter.restore();
}

} // namespace twh::render
