#pragma once
// Command-line parsing shared by the apps: "--name value" or "--name=value", strict numbers.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "gravcomp/text.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp::cli {

/// A bad command line; the message is one line for stderr.
class UsageError : public gravcomp::Error {
 public:
  using gravcomp::Error::Error;
};

/// The options given, by name (without "--"); a repeatable option keeps every value in order.
class CommandLine {
 public:
  /// How many times `name` was given (0 or 1 unless it is repeatable).
  std::size_t count(const std::string& name) const;
  /// The value of an option given once (the first, for a repeatable one). Throws UsageError when absent.
  const std::string& at(const std::string& name) const;
  /// Every value of `name`, in order; empty when absent.
  const std::vector<std::string>& all(const std::string& name) const;

  void add(const std::string& name, const std::string& value) { values_[name].push_back(value); }

 private:
  std::map<std::string, std::vector<std::string>> values_;
};

/// Parses argv. Throws UsageError on a stray word, an unknown option, a missing value, or an
/// option given twice that is not in `repeatable`. Options in `flags` (and "help") take no value.
CommandLine parseOptions(int argc, char** argv, const std::vector<std::string>& known,
                         const std::vector<std::string>& flags = {}, const std::vector<std::string>& repeatable = {});

/// A comma-separated list of finite numbers; `count` > 0 demands exactly that many. Denormals
/// such as 1e-320 are finite numbers; values beyond the double range are not.
std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count = 0);

/// `text` cut at every comma ("a,,b" is three fields, "" one empty field).
std::vector<std::string> commaFields(const std::string& text);

/// A single number option: `fallback` when absent; UsageError when negative, or zero and
/// `positive` is asked for.
double numberOption(const CommandLine& options, const std::string& name, double fallback, bool positive);

/// main() for a program whose errors are all one line and exit 2: runs `run`, and for an
/// exception prints "program: message" on stderr and returns 2. `usage_hint` (e.g. " (see
/// --help)") follows the message of a UsageError.
int runReportingErrors(const char* program, int (*run)(int, char**), int argc, char** argv, const char* usage_hint = "");

// oneLine(message): the core's (gravcomp/text.hpp), here for the mains that call cli::oneLine.
// Some libraries, Simbody among them, write messages over several lines.
using gravcomp::oneLine;

}  // namespace gravcomp::cli
