#include "app/cli/CommandLine.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>

namespace twh::cli {

namespace {

std::string shortest(double value) {
  char buffer[32];
  return {buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr};
}

} // namespace

CommandLine::CommandLine(std::string usage, std::string description,
                         std::vector<OptionSpec> options)
    : usage_(std::move(usage)), description_(std::move(description)), options_(std::move(options)) {
}

const OptionSpec* CommandLine::find(const std::string& name) const {
  for (const OptionSpec& spec : options_)
    if (spec.name == name) return &spec;
  return nullptr;
}

std::optional<std::string> CommandLine::parse(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      help_ = true;
      continue;
    }
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inlineValue;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name.resize(eq);
    }
    const OptionSpec* spec = find(name);
    if (!spec) return "unknown option --" + name + " (see --help)";
    if (has(name) && !spec->repeatable) return "option --" + name + " given twice";
    if (spec->valueName.empty()) {
      if (inlineValue) return "option --" + name + " takes no value";
      values_[name].push_back("");
      continue;
    }
    if (inlineValue) {
      values_[name].push_back(*inlineValue);
    } else if (i + 1 < args.size()) {
      values_[name].push_back(args[++i]);
    } else {
      return "option --" + name + " needs a value (" + spec->valueName + ")";
    }
  }
  return std::nullopt;
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<double> CommandLine::number(const std::string& name, double min, double max,
                                          std::string& error) const {
  const auto text = value(name);
  if (!text) return std::nullopt;
  double parsed = 0;
  const char* end = text->data() + text->size();
  auto [ptr, ec] = std::from_chars(text->data(), end, parsed);
  if (ec != std::errc() || ptr != end || !std::isfinite(parsed) || parsed < min || parsed > max) {
    error = "--" + name + " expects a number from " + shortest(min) + " to " + shortest(max) +
            ", got '" + *text + "'";
    return std::nullopt;
  }
  return parsed;
}

std::optional<std::uint64_t> CommandLine::wholeNumber(const std::string& name, std::uint64_t min,
                                                      std::uint64_t max, std::string& error) const {
  const auto text = value(name);
  if (!text) return std::nullopt;
  std::uint64_t parsed = 0;
  const char* end = text->data() + text->size();
  auto [ptr, ec] = std::from_chars(text->data(), end, parsed);
  if (ec != std::errc() || ptr != end || parsed < min || parsed > max) {
    error = "--" + name + " expects a whole number from " + std::to_string(min) + " to " +
            std::to_string(max) + ", got '" + *text + "'";
    return std::nullopt;
  }
  return parsed;
}

std::string CommandLine::helpText() const {
  std::string out = "usage: " + usage_ + "\n\n" + description_ + "\n";
  if (!options_.empty()) out += "\noptions:\n";
  for (const OptionSpec& spec : options_) {
    std::string left = "  --" + spec.name + (spec.valueName.empty() ? "" : " " + spec.valueName);
    if (left.size() < 24)
      left.resize(24, ' ');
    else
      left += "  ";
    out += left + spec.help + "\n";
  }
  out += "  --help                show this help\n";
  return out;
}

std::optional<std::vector<float>> parseNumbers(const std::string& text, std::size_t count,
                                               char separator) {
  std::vector<float> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    char* end = nullptr;
    const float value = std::strtof(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
    out.push_back(value);
  }
  if (out.size() != count) return std::nullopt;
  return out;
}

int failUsage(const std::string& message) {
  std::cerr << "twh: " << message << "\n";
  return 2;
}

} // namespace twh::cli
