#include "core/models/TrainingCheckpoint.h"

#include "core/models/CheckpointFile.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <sstream>
#include <string_view>

namespace twh {
namespace {

using Json = nlohmann::ordered_json;

std::string_view floatBytes(const float* data, std::size_t count) {
  return {reinterpret_cast<const char*>(data), count * sizeof(float)};
}

/// The first entry where two take lists differ, for the refusal message.
std::string firstDifference(const Json& saved, const Json& now) {
  for (std::size_t i = 0; i < std::max(saved.size(), now.size()); ++i) {
    const auto show = [](const Json& list, std::size_t k) {
      return k < list.size() ? list[k][0].get<std::string>() + " (" +
                                   std::to_string(list[k][1].get<std::size_t>()) + " frames)"
                             : std::string("nothing");
    };
    if (i >= saved.size() || i >= now.size() || saved[i] != now[i])
      return "take " + std::to_string(i + 1) + " is " + show(saved, i) + " in the checkpoint, " +
             show(now, i) + " now";
  }
  return "";
}

} // namespace

std::string randomText(const std::mt19937_64& random) {
  std::ostringstream out;
  out << random;
  return out.str();
}

Result<Done> saveTrainingCheckpoint(const std::filesystem::path& file,
                                    const CheckpointIdentity& identity,
                                    const TrainingPosition& position, FingerModel& model,
                                    const std::vector<std::vector<float>>& bestParameters) {
  const OptimizerState optimizer = model.optimizerState();
  const std::vector<ParameterView> params = model.parameters();
  Json state;
  state["options"] = identity.options;
  state["data"] = identity.data;
  state["epoch"] = position.epoch;
  state["batch"] = position.batch;
  state["steps"] = position.steps;
  state["epoch_random"] = position.epochRandom;
  state["loss_sum"] = position.lossSum;
  state["mse_sum"] = position.mseSum;
  state["loss_count"] = position.lossCount;
  state["train_loss"] = position.trainLosses;
  state["train_mse"] = position.trainMse;
  state["validation_loss"] = position.validationLosses;
  state["best_epoch"] = position.bestEpoch;
  state["best_validation_loss"] = position.bestEpoch ? position.best : 0.0;
  state["kl_warmup_epochs"] = position.warmupEpochs;
  state["seconds"] = position.seconds;
  Json adamSteps = Json::array();
  std::vector<CheckpointBlob> blobs{{"random", optimizer.random}};
  for (std::size_t i = 0; i < params.size(); ++i) {
    blobs.push_back({"parameter/" + params[i].name, floatBytes(params[i].data, params[i].count)});
    if (!bestParameters.empty())
      blobs.push_back({"best/" + params[i].name,
                       floatBytes(bestParameters[i].data(), bestParameters[i].size())});
    if (!optimizer.adam.empty()) {
      const AdamMoments& m = optimizer.adam[i];
      adamSteps.push_back(m.step);
      blobs.push_back({"adam_avg/" + params[i].name, floatBytes(m.expAvg.data(), m.expAvg.size())});
      blobs.push_back(
          {"adam_sq/" + params[i].name, floatBytes(m.expAvgSq.data(), m.expAvgSq.size())});
    }
  }
  state["adam_steps"] = adamSteps;
  return writeCheckpointFile(file, state.dump(), blobs);
}

Result<Done> resumeTrainingCheckpoint(const std::filesystem::path& file,
                                      const CheckpointIdentity& identity, int epochs,
                                      TrainingPosition& position, std::mt19937_64& random,
                                      FingerModel& model,
                                      std::vector<std::vector<float>>& bestParameters) {
  auto contents = readCheckpointFile(file);
  if (!contents) return contents.error();
  const auto refuse = [&](const std::string& why) -> Result<Done> {
    return Error{file.string(), 0, "cannot resume: " + why};
  };
  try {
    const Json state = Json::parse(contents->stateJson);
    const Json& options = identity.options;
    for (const auto& [key, value] : options.items())
      if (state.at("options").value(key, Json()) != value)
        return refuse("the checkpoint was made with " + key + " " +
                      state.at("options").value(key, Json()).dump() + ", this run has " +
                      value.dump());
    const Json& data = identity.data;
    for (const char* part : {"train", "validation"})
      if (state.at("data").at(part) != data[part])
        return refuse(std::string("the data differ: ") + part + " " +
                      firstDifference(state.at("data").at(part), data[part]));
    if (state.at("data").at("normalisation_fnv1a") != data["normalisation_fnv1a"])
      return refuse("the data differ: the takes' features give another normalisation");
    position.epoch = state.at("epoch").get<int>();
    if (position.epoch - 1 > epochs)
      return refuse(std::to_string(position.epoch - 1) + " epochs are done, --epochs " +
                    std::to_string(epochs) + " asks for fewer");
    position.batch = state.at("batch").get<std::size_t>();
    position.steps = state.at("steps").get<std::size_t>();
    position.epochRandom = state.at("epoch_random").get<std::string>();
    position.lossSum = state.at("loss_sum").get<double>();
    position.mseSum = state.at("mse_sum").get<double>();
    position.lossCount = state.at("loss_count").get<std::size_t>();
    position.trainLosses = state.at("train_loss");
    position.trainMse = state.at("train_mse");
    position.validationLosses = state.at("validation_loss");
    position.bestEpoch = state.at("best_epoch").get<int>();
    if (position.bestEpoch) position.best = state.at("best_validation_loss").get<double>();
    position.warmupEpochs = state.at("kl_warmup_epochs").get<int>();
    position.seconds = state.at("seconds").get<double>();
    std::istringstream randomState(position.epochRandom);
    randomState >> random;
    if (!randomState) return refuse("the shuffling generator state is damaged");

    const std::vector<ParameterView> params = model.parameters();
    const Json& adamSteps = state.at("adam_steps");
    if (!adamSteps.empty() && adamSteps.size() != params.size())
      return refuse("Adam state for " + std::to_string(adamSteps.size()) + " of " +
                    std::to_string(params.size()) + " parameters");
    OptimizerState optimizer;
    optimizer.random = std::string(contents->blob("random").value_or(""));
    const auto floats = [&](const std::string& name, std::size_t count,
                            float* out) -> std::optional<std::string> {
      const auto bytes = contents->blob(name);
      if (!bytes) return "it has no " + name;
      if (bytes->size() != count * sizeof(float)) return name + " has the wrong size";
      std::memcpy(out, bytes->data(), bytes->size());
      return std::nullopt;
    };
    if (position.bestEpoch) bestParameters.assign(params.size(), {});
    for (std::size_t i = 0; i < params.size(); ++i) {
      const ParameterView& p = params[i];
      if (auto problem = floats("parameter/" + p.name, p.count, p.data)) return refuse(*problem);
      if (position.bestEpoch) {
        bestParameters[i].resize(p.count);
        if (auto problem = floats("best/" + p.name, p.count, bestParameters[i].data()))
          return refuse(*problem);
      }
      if (!adamSteps.empty()) {
        AdamMoments m;
        m.step = adamSteps[i].get<std::int64_t>();
        m.expAvg.resize(p.count);
        m.expAvgSq.resize(p.count);
        if (auto problem = floats("adam_avg/" + p.name, p.count, m.expAvg.data()))
          return refuse(*problem);
        if (auto problem = floats("adam_sq/" + p.name, p.count, m.expAvgSq.data()))
          return refuse(*problem);
        optimizer.adam.push_back(std::move(m));
      }
    }
    if (auto problem = model.restoreOptimizerState(optimizer)) return refuse(*problem);
  } catch (const Json::exception& error) {
    return refuse(std::string("the checkpoint state is incomplete (") + error.what() + ")");
  }
  return Done{};
}

} // namespace twh
