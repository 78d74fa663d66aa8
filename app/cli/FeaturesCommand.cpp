#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/features/ExtractFeatures.h"
#include "core/features/FeatureCsv.h"

#include <iostream>

namespace twh::cli {

int runFeatures(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh features AUDIO [--out FILE.csv] [--rate 100|90|10]",
      "Computes the eGeMAPS v02 Loudness and alphaRatio of an audio file as openSMILE 3.0.2\n"
      "does (20 ms frames every 10 ms, channels averaged, any sample rate from 4 kHz), raw and\n"
      "smoothed over 3 frames, as CSV with the columns\n"
      "  frameTime,Loudness,alphaRatio,Loudness_sma3,alphaRatio_sma3\n"
      "--rate 90 or 10 averages the 10 ms frames that start in each 1/90 s or 1/10 s\n"
      "interval (motion and model frames); 100 keeps openSMILE's frames as they are.",
      {{"out", "FILE.csv", "write the CSV to FILE.csv (atomically) instead of standard output"},
       {"rate", "FPS", "frames per second: 100 (default, openSMILE's frames), 90 or 10"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() != 1)
    return failUsage("features expects one audio file (see twh features --help)");

  const std::string rateText = cmd.value("rate").value_or("100");
  if (rateText != "100" && rateText != "90" && rateText != "10")
    return failUsage("--rate expects 100, 90 or 10, got '" + rateText + "'");
  const int rate = std::stoi(rateText);

  auto track = extractFeatures(cmd.positional()[0]);
  if (!track) return failUsage(track.error().text());
  if (rate != 100) *track = resampleTrack(*track, rate);

  if (const auto out = cmd.value("out")) {
    if (auto written = writeFeatureCsvFile(*out, *track); !written)
      return failUsage(written.error().text());
    std::cout << "wrote " << track->size() << " frames ("
              << (rate == 100 ? std::string("openSMILE's 10 ms frames") : rateText + " fps")
              << ") to " << *out << "\n";
    return 0;
  }
  writeFeatureCsv(std::cout, *track);
  std::cout.flush();
  if (!std::cout) return failUsage("cannot write the CSV to standard output");
  return 0;
}

} // namespace twh::cli
