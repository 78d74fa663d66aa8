#include "app/cli/CommandLine.h"
#include "app/ml/MlCommands.h"
#include "core/models/ModelFile.h"

#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <type_traits>

namespace twh::cli {

namespace {

/// A number of the training summary, 0 when missing or of another kind: a file's summary
/// is kept verbatim, and a damaged one must not abort the command.
template <class T> T summaryNumber(const nlohmann::ordered_json& summary, const char* key) {
  const auto it = summary.find(key);
  if (it == summary.end()) return T{};
  if constexpr (std::is_integral_v<T>)
    return it->is_number_integer() ? it->get<T>() : T{};
  else
    return it->is_number() ? it->get<T>() : T{};
}

} // namespace

int runModel(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh model FILE [--json] | twh model --arch tcn|lstm|vrnn --preset paper|small [--json]",
      "Describes a model file (architecture, preset, layer sizes, parameter count, training\n"
      "summary) after checking it fully, or a fresh model of an architecture and preset.",
      {{"arch", "A", "tcn, lstm or vrnn (instead of FILE)"},
       {"preset", "P", "paper or small (with --arch; default small)"},
       {"json", "", "print one JSON object (key parameters: the parameter count)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  nlohmann::ordered_json out;
  if (cmd.has("arch")) {
    if (!cmd.positional().empty()) return failUsage("give either FILE or --arch, not both");
    const auto arch = parseArchitecture(*cmd.value("arch"));
    if (!arch)
      return failUsage("--arch must be tcn, lstm or vrnn, not '" + *cmd.value("arch") + "'");
    const auto preset = parsePreset(cmd.value("preset").value_or("small"));
    if (!preset) return failUsage("--preset must be paper or small");
    const SynthesisLayout& twh = twhSynthesisSkeleton().layout;
    const ModelSpec spec = makeModelSpec(*arch, *preset, twh.inputDim(), twh.outputDim());
    out["architecture"] = architectureName(*arch);
    out["preset"] = presetName(*preset);
    out["sizes"] = {{"hidden", spec.sizes.hidden},
                    {"recurrent", spec.sizes.recurrent},
                    {"latent", spec.sizes.latent},
                    {"layers", spec.sizes.layers}};
    out["parameters"] = createFingerModel(spec, 0)->parameterCount();
  } else {
    if (cmd.positional().size() != 1)
      return failUsage("model expects one model FILE or --arch (see twh model --help)");
    auto loaded = loadModelFile(cmd.positional()[0]);
    if (!loaded) return failUsage(loaded.error().text());
    const ModelSpec& spec = loaded->model->spec();
    out["file"] = cmd.positional()[0];
    out["architecture"] = architectureName(spec.architecture);
    out["preset"] = presetName(spec.preset);
    out["sizes"] = {{"hidden", spec.sizes.hidden},
                    {"recurrent", spec.sizes.recurrent},
                    {"latent", spec.sizes.latent},
                    {"layers", spec.sizes.layers}};
    out["parameters"] = loaded->model->parameterCount();
    out["training"] = nlohmann::ordered_json::parse(loaded->trainingJson);
  }
  if (cmd.has("json")) return std::cout << out.dump(2) << "\n", 0;
  std::cout << "architecture: " << out["architecture"].get<std::string>() << "\n"
            << "preset:       " << out["preset"].get<std::string>() << "\n"
            << "sizes:        " << out["sizes"].dump() << "\n"
            << "parameters:   " << out["parameters"] << "\n";
  if (out.contains("training")) {
    const auto& t = out["training"];
    std::cout << "training:     " << summaryNumber<std::int64_t>(t, "epochs") << " epochs on "
              << summaryNumber<std::int64_t>(t, "takes_train") << " takes ("
              << summaryNumber<std::int64_t>(t, "frames_train") << " frames), best epoch "
              << summaryNumber<std::int64_t>(t, "best_epoch") << ", validation loss "
              << summaryNumber<double>(t, "best_validation_loss") << "\n";
  }
  return 0;
}

} // namespace twh::cli
