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

void paintBurnIn(QImage& image, const std::string& takeName, double takeSeconds) {
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  QFont font = painter.font();
  font.setPixelSize(std::clamp(image.height() / 30, 11, 32));
  font.setStyleHint(QFont::Monospace);
  painter.setFont(font);
  const QFontMetrics metrics(font);
  const int pad = metrics.height() / 3;
  const QString text = QString::fromStdString(takeName + "   " + formatTimeCode(takeSeconds));
  const int width = metrics.horizontalAdvance(text) + 2 * pad;
  const int height = metrics.height() + pad;
  const QRect box(image.width() - width - pad, image.height() - height - pad, width, height);
  painter.fillRect(box, QColor(255, 255, 255, 170));
  painter.setPen(QColor(40, 40, 45));
  painter.drawText(box, Qt::AlignCenter, text);
}

} // namespace twh::exporter
