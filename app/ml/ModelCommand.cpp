#include "app/cli/CommandLine.h"
#include "app/ml/MlCommands.h"
#include "core/models/ModelFile.h"

#include <iostream>
#include <nlohmann/json.hpp>

namespace twh::cli {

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
    const ModelSpec spec = makeModelSpec(*arch, *preset);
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
    std::cout << "training:     " << t.value("epochs", 0) << " epochs on "
              << t.value("takes_train", 0) << " takes (" << t.value("frames_train", 0)
              << " frames), best epoch " << t.value("best_epoch", 0) << ", validation loss "
              << t.value("best_validation_loss", 0.0) << "\n";
  }
  return 0;
}

} // namespace twh::cli
