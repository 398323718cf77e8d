#include "command_line.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace gravcomp::cli {

std::size_t CommandLine::count(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? 0 : it->second.size();
}

const std::string& CommandLine::at(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) throw UsageError("option --" + name + " is required");
  return it->second.front();
}

const std::vector<std::string>& CommandLine::all(const std::string& name) const {
  static const std::vector<std::string> none;
  const auto it = values_.find(name);
  return it == values_.end() ? none : it->second;
}

CommandLine parseOptions(int argc, char** argv, const std::vector<std::string>& known,
                         const std::vector<std::string>& flags, const std::vector<std::string>& repeatable) {
  const auto listed = [](const std::vector<std::string>& list, const std::string& word) {
    return std::find(list.begin(), list.end(), word) != list.end();
  };
  CommandLine options;
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + word + "'");
    word = word.substr(2);
    std::string value;
    const std::size_t equals = word.find('=');
    if (equals != std::string::npos) {
      value = word.substr(equals + 1);
      word = word.substr(0, equals);
      if (word == "help" || listed(flags, word)) throw UsageError("option --" + word + " takes no value");
    } else if (word != "help" && !listed(flags, word)) {
      if (i + 1 >= argc) throw UsageError("option --" + word + " needs a value");
      value = argv[++i];
    }
    if (!listed(known, word)) throw UsageError("unknown option --" + word);
    if (options.count(word) && !listed(repeatable, word)) throw UsageError("option --" + word + " is given twice");
    options.add(word, value);
  }
  return options;
}

std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count) {
  std::vector<double> numbers;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(item.c_str(), &end);
    // strtod sets ERANGE for an underflow too (1e-320, a denormal): that is still a finite number.
    const bool overflow = errno == ERANGE && std::abs(value) == HUGE_VAL;
    if (item.empty() || end != item.c_str() + item.size() || overflow || !std::isfinite(value))
      throw UsageError("--" + option + ": '" + item + "' is not a finite number (expected a comma-separated list)");
    numbers.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (count > 0 && numbers.size() != count)
    throw UsageError("--" + option + " needs " + std::to_string(count) + " numbers, got " + std::to_string(numbers.size()));
  return numbers;
}

double numberOption(const CommandLine& options, const std::string& name, double fallback, bool positive) {
  if (!options.count(name)) return fallback;
  const double v = parseNumbers(name, options.at(name), 1)[0];
  if (v < 0 || (positive && v == 0)) throw UsageError("--" + name + " must be " + (positive ? "positive" : "non-negative"));
  return v;
}

}  // namespace gravcomp::cli
