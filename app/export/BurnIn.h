#pragma once

#include <QImage>
#include <string>

namespace twh::exporter {

/// A take time as a time code, "HH:MM:SS.mmm" (milliseconds rounded; negative times
/// are shown as 0).
std::string formatTimeCode(double seconds);

/// Paints the take's name and the time code of the frame at the image's bottom right, on a
/// translucent plate so it reads over the floor and the background alike.
void paintBurnIn(QImage& image, const std::string& takeName, double takeSeconds);

} // namespace twh::exporter
