#pragma once

#include "core/annotations/Annotations.h"

#include <QImage>
#include <string>
#include <vector>

namespace twh::exporter {

/// A take time as a time code, "HH:MM:SS.mmm" (milliseconds rounded; negative times
/// are shown as 0).
std::string formatTimeCode(double seconds);

/// Paints the take's name and the time code of the frame at the image's bottom right, on a
/// translucent plate so it reads over the floor and the background alike.
void paintBurnIn(QImage& image, const std::string& takeName, double takeSeconds);

/// One line per tier, "tier: label" with the label of the tier's interval at the time
/// ("-" when none holds it or it is unlabelled).
std::vector<std::string> annotationLines(const AnnotationDocument& annotations, double takeSeconds);

/// Paints the lines at the image's top right (pane labels are top left, the ghost legend
/// bottom left), on the same plate as paintBurnIn's; nothing when there are none.
void paintAnnotationBurnIn(QImage& image, const std::vector<std::string>& lines);

/// Height of the band a clip of several panes keeps under them for its burn-in.
int burnInBandHeight(int imageHeight);
/// Paints the bottom `band` pixels of the image as that band: the annotation lines (if any)
/// side by side at the left, the take's name and time code at the right.
void paintBurnInBand(QImage& image, int band, const std::string& takeName, double takeSeconds,
                     const std::vector<std::string>& annotationLines);

} // namespace twh::exporter
