#include "app/studio/annotations/AnnotationTrack.h"

#include <catch2/catch.hpp>

using namespace twh::studio;

TEST_CASE("WCAG contrast ratios: black on white is 21, a colour on itself 1") {
  CHECK(contrastRatio(Qt::black, Qt::white) == Approx(21.0));
  CHECK(contrastRatio(Qt::white, Qt::black) == Approx(21.0));
  CHECK(contrastRatio(QColor(0x4f, 0x8f, 0xd8), QColor(0x4f, 0x8f, 0xd8)) == Approx(1.0));
  // #777 on white is the textbook 4.48:1, just short of AA.
  CHECK(contrastRatio(QColor(0x77, 0x77, 0x77), Qt::white) == Approx(4.48).margin(0.01));
}

TEST_CASE("interval labels read at 4.5:1 or more on every tier colour, selected or not") {
  for (std::size_t tier = 0; tier < 12; ++tier)
    for (bool selected : {false, true})
      for (bool labelled : {false, true}) {
        const IntervalColours colours = intervalColours(tier, selected, labelled);
        INFO("tier " << tier << (selected ? " selected" : "") << (labelled ? " labelled" : ""));
        CHECK(contrastRatio(colours.fill, colours.label) >= 4.5);
        // The selected interval stands out from the others of its tier.
        if (selected)
          CHECK(colours.fill.lightness() >
                intervalColours(tier, false, labelled).fill.lightness() + 60);
      }
}
