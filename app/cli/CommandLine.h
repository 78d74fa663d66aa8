#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace twh::cli {

/// One option of a subcommand: a flag when valueName is empty, else it takes a value.
struct OptionSpec {
  std::string name;      ///< without the leading "--"
  std::string valueName; ///< shown in help, e.g. "FILE"
  std::string help;
  bool repeatable = false;
};

/// A small option parser for one subcommand: "--name value", "--name=value", flags,
/// positionals, and a generated --help text.
class CommandLine {
public:
  CommandLine(std::string usage, std::string description, std::vector<OptionSpec> options);

  /// Parses arguments after the subcommand name. Returns an error message on unknown
  /// options, missing values or repeated single options.
  std::optional<std::string> parse(const std::vector<std::string>& args);

  bool helpRequested() const { return help_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  std::string helpText() const;

  /// Parses an option's value as a number within [min, max]; nullopt plus a message in
  /// `error` when it is not one.
  std::optional<double> number(const std::string& name, double min, double max,
                               std::string& error) const;
  /// The same for whole numbers (frame indices, counts, seeds).
  std::optional<std::uint64_t> wholeNumber(const std::string& name, std::uint64_t min,
                                           std::uint64_t max, std::string& error) const;

private:
  const OptionSpec* find(const std::string& name) const;

  std::string usage_;
  std::string description_;
  std::vector<OptionSpec> options_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

/// Numbers separated by `separator` ("1280x720" with 'x', "0,90,0" with ','), exactly
/// `count` finite ones; nullopt for anything else.
std::optional<std::vector<float>> parseNumbers(const std::string& text, std::size_t count,
                                               char separator);

/// Prints "twh: message" to stderr and returns the bad-input exit status 2.
int failUsage(const std::string& message);

} // namespace twh::cli
