#pragma once
// Command-line parsing for gravcomp-eval: "--name value" or "--name=value", strict numbers.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gravcomp::eval {

/// A bad command line; the message is one line for stderr.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Options by name (without "--"). Throws UsageError on a stray word, a repeated or unknown
/// option, or a missing value.
/// Options in `flags` (and "help") take no value.
std::map<std::string, std::string> parseOptions(int argc, char** argv, const std::vector<std::string>& known,
                                                const std::vector<std::string>& flags = {});

/// A comma-separated list of finite numbers; `count` > 0 demands exactly that many.
std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count = 0);

/// A single number option: `fallback` when absent; UsageError when negative, or zero and
/// `positive` is asked for.
double numberOption(const std::map<std::string, std::string>& options, const std::string& name, double fallback,
                    bool positive);

}  // namespace gravcomp::eval
