// The shared command-line parser: repeatable options keep every value, others refuse a second
// one; numbers are strict but a denormal is a number.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "command_line.hpp"

namespace {
using gravcomp::cli::UsageError;

gravcomp::cli::CommandLine parse(std::vector<std::string> words, const std::vector<std::string>& repeatable = {"folded"}) {
  words.insert(words.begin(), "tool");
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  return gravcomp::cli::parseOptions(static_cast<int>(argv.size()), argv.data(), {"q", "folded", "strict"}, {"strict"}, repeatable);
}

TEST(CommandLine, RepeatableOptionsKeepEveryValueInOrder) {
  const auto options = parse({"--folded", "a=1", "--q", "0.5", "--folded=b=2", "--strict"});
  EXPECT_EQ(options.count("folded"), 2u);
  EXPECT_EQ(options.all("folded"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_EQ(options.at("folded"), "a=1");
  EXPECT_EQ(options.at("q"), "0.5");
  EXPECT_EQ(options.count("strict"), 1u);
  EXPECT_TRUE(options.all("absent").empty());
  EXPECT_THROW(options.at("absent"), UsageError);
}

TEST(CommandLine, OtherOptionsAreGivenOnce) {
  try {
    parse({"--q", "1", "--q", "2"});
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--q is given twice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse({"--folded", "a=1", "--folded", "b=2"}, {}), UsageError);
  EXPECT_THROW(parse({"--bogus", "1"}), UsageError);
  EXPECT_THROW(parse({"stray"}), UsageError);
  EXPECT_THROW(parse({"--q"}), UsageError);
  EXPECT_THROW(parse({"--strict=no"}), UsageError) << "a flag takes no value";
}

TEST(CommandLine, DenormalsAreNumbersOverflowIsNot) {
  const auto numbers = gravcomp::cli::parseNumbers("q", "1e-320, -4.9e-324,0");
  ASSERT_EQ(numbers.size(), 3u);
  EXPECT_GT(numbers[0], 0.0);
  EXPECT_LT(numbers[0], std::numeric_limits<double>::min());
  EXPECT_LT(numbers[1], 0.0);
  for (const char* bad : {"1e309", "-1e400", "nan", "inf", "1,,2", "0x", ""})
    EXPECT_THROW(gravcomp::cli::parseNumbers("q", bad), UsageError) << bad;
}
}  // namespace
