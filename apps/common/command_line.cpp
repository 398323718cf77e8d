#include "command_line.hpp"

#include <algorithm>
#include <iostream>

#include "gravcomp/number_list.hpp"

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
      if (!listed(known, word)) throw UsageError("unknown option --" + word);
      if (word == "help" || listed(flags, word)) throw UsageError("option --" + word + " takes no value");
    } else if (word != "help" && !listed(flags, word)) {
      if (!listed(known, word)) throw UsageError("unknown option --" + word);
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
  std::string bad;
  if (!parseNumberList(text, numbers, bad))
    throw UsageError("--" + option + ": '" + bad + "' is not a finite number (expected a comma-separated list)");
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

std::vector<std::string> commaFields(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    parts.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return parts;
}

int runReportingErrors(const char* program, int (*run)(int, char**), int argc, char** argv, const char* usage_hint) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << program << ": " << oneLine(e.what()) << usage_hint << "\n";
  } catch (const std::exception& e) {
    std::cerr << program << ": " << oneLine(e.what()) << "\n";
  }
  return 2;
}

}  // namespace gravcomp::cli
