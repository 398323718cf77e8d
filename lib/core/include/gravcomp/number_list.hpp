#pragma once
// Strict reading of numbers from text, for command lines, scenario files and the like: the whole
// item must be one finite number. One rule for every reader in the project.

#include <string>
#include <vector>

namespace gravcomp {

/// Reads `text` (spaces and tabs around it allowed) as one finite number. A denormal such as
/// 1e-320 counts; values beyond the double range, NaN, infinity, hex floats and trailing words do
/// not. Returns false, leaving `value` alone, when `text` is not such a number.
bool parseFiniteNumber(const std::string& text, double& value);

/// A comma-separated list of finite numbers. Returns false with the offending item in
/// `bad_item` (trimmed) when one is not; `numbers` then holds the items read before it.
bool parseNumberList(const std::string& text, std::vector<double>& numbers, std::string& bad_item);

}  // namespace gravcomp
