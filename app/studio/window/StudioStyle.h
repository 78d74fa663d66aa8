#pragma once

class QApplication;

namespace twh::studio {

/// The studio's look: Qt's Fusion style with a dark palette, as editors of video and
/// audio use, so that the viewport and the timeline are the brightest things on screen.
void applyStudioStyle(QApplication& app);

} // namespace twh::studio
