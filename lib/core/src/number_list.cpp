#include "gravcomp/number_list.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace gravcomp {
namespace {
std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t"), last = text.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}
}  // namespace

bool parseFiniteNumber(const std::string& text, double& value) {
  const std::string item = trimmed(text);
  // strtod takes "0x1p3" and "infinity"; a number here is decimal.
  if (item.empty() || item.find_first_of("xXnN") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(item.c_str(), &end);
  // ERANGE also marks an underflow (a denormal), which is still a finite number.
  const bool overflow = errno == ERANGE && std::abs(parsed) == HUGE_VAL;
  if (end != item.c_str() + item.size() || overflow || !std::isfinite(parsed)) return false;
  value = parsed;
  return true;
}

bool parseNumberList(const std::string& text, std::vector<double>& numbers, std::string& bad_item) {
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double value = 0.0;
    if (!parseFiniteNumber(item, value)) {
      bad_item = trimmed(item);
      return false;
    }
    numbers.push_back(value);
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

}  // namespace gravcomp
