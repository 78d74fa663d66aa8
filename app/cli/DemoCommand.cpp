#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/takes/DemoTakeGenerator.h"

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>

namespace twh::cli {

int runDemo(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh demo DIR [--seconds S] [--takes K] [--seed N] [--rate 16000|48000] [--no-fingers]",
      "Writes K synthetic takes shaped like the Talking With Hands data into DIR (created\n"
      "if missing): the real 83-joint hierarchy at 90 fps with idle sway and beat\n"
      "gestures, and a mono 16-bit WAV of a synthetic voice whose syllables the gestures\n"
      "follow. Finger motion is a documented function of arm motion and voice energy\n"
      "plus noise (core/takes/DemoTakeGenerator.h). Files are named as in the TWH\n"
      "release: take{N}_hasFingers_deep{N+100}_scale_local.bvh and take{N}_deep{N+100}.wav.\n"
      "The same seed gives the same bytes.",
      {{"seconds", "S", "length of each take, 1 to 14400 (default 60)"},
       {"takes", "K", "number of takes, 1 to 1000 (default 1)"},
       {"seed", "N", "random seed, a whole number (default 1)"},
       {"rate", "HZ", "audio sample rate, 16000 or 48000 (default 16000)"},
       {"no-fingers", "", "fingers keep one fixed pose (noFingers takes)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() != 1)
    return failUsage("demo expects one output folder (see twh demo --help)");

  DemoTakeOptions options;
  std::string error;
  if (cmd.has("seconds")) {
    const auto seconds = cmd.number("seconds", 1.0, 14400.0, error);
    if (!seconds) return failUsage(error);
    options.seconds = *seconds;
  }
  const std::uint64_t takes = cmd.wholeNumber("takes", 1, 1000, error).value_or(1);
  if (!error.empty()) return failUsage(error);
  options.seed = cmd.wholeNumber("seed", 0, UINT64_MAX, error).value_or(options.seed);
  if (!error.empty()) return failUsage(error);
  if (auto text = cmd.value("rate")) {
    if (*text != "16000" && *text != "48000")
      return failUsage("--rate expects 16000 or 48000, got '" + *text + "'");
    options.sampleRate = std::stoi(*text);
  }
  options.fingers = !cmd.has("no-fingers");

  const std::filesystem::path dir = cmd.positional()[0];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    return failUsage(dir.string() + ": cannot create the folder" +
                     (ec ? ": " + ec.message() : std::string()));

  for (std::uint64_t take = 1; take <= takes; ++take) {
    options.takeNumber = int(take);
    const auto written = writeDemoTake(dir, options);
    if (!written) return failUsage(written.error().text());
    std::cout << written->bvh.string() << "\n" << written->wav.string() << "\n";
  }
  return 0;
}

} // namespace twh::cli
