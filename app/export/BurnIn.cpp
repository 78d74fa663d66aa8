#include "app/export/BurnIn.h"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace twh::exporter {

std::string formatTimeCode(double seconds) {
  const long long millis = std::llround(std::max(seconds, 0.0) * 1000.0);
  char text[32];
  std::snprintf(text, sizeof text, "%02lld:%02lld:%02lld.%03lld", millis / 3600000,
                millis / 60000 % 60, millis / 1000 % 60, millis % 1000);
  return text;
}

namespace {

QFont burnInFont(int imageHeight) {
  QFont font;
  font.setPixelSize(std::clamp(imageHeight / 30, 11, 32));
  font.setStyleHint(QFont::Monospace);
  return font;
}

/// Lines of text on a translucent plate at the image's top or bottom right corner, so they
/// read over the floor and the background alike.
void paintPlate(QImage& image, const std::vector<std::string>& lines, bool top) {
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  const QFont font = burnInFont(image.height());
  painter.setFont(font);
  const QFontMetrics metrics(font);
  const int pad = metrics.height() / 3;
  int width = 0;
  for (const std::string& line : lines)
    width = std::max(width, metrics.horizontalAdvance(QString::fromStdString(line)));
  width += 2 * pad;
  const int height = int(lines.size()) * metrics.height() + pad;
  const QRect box(image.width() - width - pad, top ? pad : image.height() - height - pad, width,
                  height);
  painter.fillRect(box, QColor(255, 255, 255, 170));
  painter.setPen(QColor(40, 40, 45));
  for (std::size_t i = 0; i < lines.size(); ++i)
    painter.drawText(QRect(box.left() + pad, box.top() + pad / 2 + int(i) * metrics.height(),
                           width - 2 * pad, metrics.height()),
                     Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(lines[i]));
}

} // namespace

void paintBurnIn(QImage& image, const std::string& takeName, double takeSeconds) {
  paintPlate(image, {takeName + "   " + formatTimeCode(takeSeconds)}, false);
}

std::vector<std::string> annotationLines(const AnnotationDocument& annotations,
                                         double takeSeconds) {
  const auto ms = std::int64_t(std::floor(takeSeconds * 1000.0));
  std::vector<std::string> lines;
  for (const Tier& tier : annotations.tiers()) {
    const auto index = tier.intervalAt(ms);
    const std::string& label = index ? tier.intervals[*index].label : std::string();
    lines.push_back(tier.name + ": " + (label.empty() ? "-" : label));
  }
  return lines;
}

void paintAnnotationBurnIn(QImage& image, const std::vector<std::string>& lines) {
  if (!lines.empty()) paintPlate(image, lines, true);
}

int burnInBandHeight(int imageHeight) {
  return QFontMetrics(burnInFont(imageHeight)).height() * 4 / 3;
}

void paintBurnInBand(QImage& image, int band, const std::string& takeName, double takeSeconds,
                     const std::vector<std::string>& annotationLines) {
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setFont(burnInFont(image.height()));
  const QRect area(0, image.height() - band, image.width(), band);
  painter.fillRect(area, QColor(38, 40, 45));
  painter.setPen(QColor(235, 235, 238));
  const int pad = band / 4;
  const QRect text = area.adjusted(pad, 0, -pad, 0);
  painter.drawText(text, Qt::AlignRight | Qt::AlignVCenter,
                   QString::fromStdString(takeName + "   " + formatTimeCode(takeSeconds)));
  std::string joined;
  for (const std::string& line : annotationLines)
    joined += (joined.empty() ? "" : "   ") + line;
  painter.setPen(QColor(255, 236, 170));
  painter.drawText(text, Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(joined));
}

} // namespace twh::exporter
