// The hub's subscription matcher: the same answers as POSIX extended regular expressions on the
// syntax it takes, linear time on the patterns that make backtracking matchers hang, and a clear
// refusal of the rest.
#include <cstdio>
#include <random>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "channel_pattern.hpp"
#include "requests.hpp"
#include "tcpq_protocol.hpp"

namespace {
using gravcomp::hub::ChannelPattern;

bool matches(const std::string& pattern, const std::string& channel) {
  std::string why;
  const auto p = ChannelPattern::compile(pattern, why);
  EXPECT_TRUE(p) << pattern << ": " << why;
  return p && p->matches(channel);
}

bool refused(const std::string& pattern) {
  std::string why;
  const bool no = !ChannelPattern::compile(pattern, why);
  EXPECT_TRUE(!no || !why.empty()) << "a refusal says why";
  return no;
}

TEST(ChannelPattern, TheSubscriptionsLcmUsersWrite) {
  EXPECT_TRUE(matches("GRAVCOMP_STATUS", "GRAVCOMP_STATUS"));
  EXPECT_FALSE(matches("GRAVCOMP_STATUS", "GRAVCOMP_STATUS2")) << "the whole name must match";
  EXPECT_FALSE(matches("GRAVCOMP_STATUS", "X_GRAVCOMP_STATUS"));
  EXPECT_TRUE(matches(".*", "ANYTHING"));
  EXPECT_TRUE(matches(".*", ""));
  EXPECT_TRUE(matches("GRAVCOMP_.*", "GRAVCOMP_ACCEL"));
  EXPECT_FALSE(matches("GRAVCOMP_.*", "OTHER"));
  EXPECT_TRUE(matches("^GRAVCOMP_(ACCEL|GYRO)$", "GRAVCOMP_GYRO"));
  EXPECT_FALSE(matches("GRAVCOMP_(ACCEL|GYRO)", "GRAVCOMP_STATUS"));
  EXPECT_TRUE(matches("ARM[0-9]+_STATE", "ARM12_STATE"));
  EXPECT_FALSE(matches("ARM[0-9]+_STATE", "ARM_STATE"));
  EXPECT_TRUE(matches("[^X]?Y", "Y"));
  EXPECT_TRUE(matches("a\\.b", "a.b"));
  EXPECT_FALSE(matches("a\\.b", "axb"));
  EXPECT_TRUE(matches("[]a]", "]"));
  EXPECT_TRUE(matches("", ""));
  EXPECT_FALSE(matches("", "A"));
}

TEST(ChannelPattern, OutsideTheSyntaxIsRefusedWithAReason) {
  for (const char* p : {"a{2}", "(a)\\1", "(?=a)", "[[:alpha:]]", "(ab", "ab)", "*a", "a|*", "[z-a]", "[abc", "a\\", "a^b", "a$b"})
    EXPECT_TRUE(refused(p)) << p;
  EXPECT_TRUE(refused(std::string(257, 'a')));
}

TEST(ChannelPattern, BacktrackingKillersTakeLinearTime) {
  // std::regex takes minutes on the first with 26 a's; here each is one pass over 100 000 bytes.
  const std::string as(100000, 'a');
  EXPECT_FALSE(matches("(a*)*b", as));
  EXPECT_FALSE(matches("(a|a)*b", as));
  EXPECT_FALSE(matches("(a+)+b", as));
  EXPECT_TRUE(matches("(a*)*", as));
  EXPECT_FALSE(matches("(.*)*(.*)*(.*)*x", as));
  std::string nested;
  for (int i = 0; i < 80; ++i) nested += "(";
  nested += "a";
  for (int i = 0; i < 80; ++i) nested += ")*";
  EXPECT_TRUE(matches(nested, "aaaa")) << "deep nesting, no recursion";
}

// Random patterns over a small alphabet against std::regex's POSIX extended grammar, on inputs
// short enough for it.
TEST(ChannelPattern, AgreesWithPosixExtendedOnRandomPatterns) {
  std::mt19937 rng(11);
  const std::string atoms[] = {"a", "b", ".", "[ab]", "[^a]", "[a-c]", "\\.", "c"};
  auto randomPattern = [&](auto& self, int depth) -> std::string {
    std::uniform_int_distribution<int> pick(0, depth > 2 ? 3 : 6);
    switch (pick(rng)) {
      case 0:
      case 1:
      case 2:
      case 3: return atoms[rng() % 8];
      case 4: return self(self, depth + 1) + self(self, depth + 1);
      case 5: return "(" + self(self, depth + 1) + "|" + self(self, depth + 1) + ")";
      default: return "(" + self(self, depth + 1) + ")" + std::string(1, "*+?"[rng() % 3]);
    }
  };
  int matched = 0;
  for (int k = 0; k < 400; ++k) {
    const std::string pattern = randomPattern(randomPattern, 0);
    const std::regex reference(pattern, std::regex::extended);
    for (int j = 0; j < 20; ++j) {
      std::string channel;
      const int length = static_cast<int>(rng() % 6);
      for (int i = 0; i < length; ++i) channel += "abc."[rng() % 4];
      const bool expected = std::regex_match(channel, reference);
      ASSERT_EQ(matches(pattern, channel), expected) << pattern << " on \"" << channel << "\"";
      matched += expected;
    }
  }
  // Of the 8000 cases, both answers in number (a matcher that always says no, or always yes, would
  // pass a run where the reference said the same).
  std::printf("%d of 8000 random cases match\n", matched);
  EXPECT_GT(matched, 400);
  EXPECT_LT(matched, 8000 - 400);
}

// The request parser: incomplete input waits, bad input is one error, good input is consumed.
std::vector<std::uint8_t> words(std::initializer_list<std::uint32_t> ws, const std::string& tail = "") {
  std::vector<std::uint8_t> b;
  for (std::uint32_t w : ws)
    for (int k = 3; k >= 0; --k) b.push_back(static_cast<std::uint8_t>(w >> (8 * k)));
  b.insert(b.end(), tail.begin(), tail.end());
  return b;
}

TEST(HubRequests, ParsesEachRequestAndWaitsForTheRest) {
  using gravcomp::hub::parseRequest;
  using gravcomp::hub::ParseResult;
  using gravcomp::hub::Request;
  namespace tcpq = gravcomp::tcpq;
  const auto hello = words({tcpq::MAGIC_CLIENT, tcpq::VERSION});
  EXPECT_EQ(parseRequest(hello.data(), 7, false).status, ParseResult::Incomplete);
  EXPECT_EQ(parseRequest(hello.data(), 8, false).request.type, Request::Handshake);
  const auto wrong = words({0x12345678, 1});
  EXPECT_EQ(parseRequest(wrong.data(), wrong.size(), false).status, ParseResult::Bad);
  auto publish = words({tcpq::MESSAGE_TYPE_PUBLISH, 3}, "ABC");
  const auto data = words({2}, "xy");
  publish.insert(publish.end(), data.begin(), data.end());
  for (std::size_t cut = 0; cut < publish.size(); ++cut)
    EXPECT_EQ(parseRequest(publish.data(), cut, true).status, ParseResult::Incomplete) << cut;
  const ParseResult p = parseRequest(publish.data(), publish.size(), true);
  ASSERT_EQ(p.status, ParseResult::Ok);
  EXPECT_EQ(p.request.type, Request::Publish);
  EXPECT_EQ(p.request.channel, "ABC");
  EXPECT_EQ(p.request.size, publish.size());
  const auto subscribe = words({tcpq::MESSAGE_TYPE_SUBSCRIBE, 2}, ".*");
  EXPECT_EQ(parseRequest(subscribe.data(), subscribe.size(), true).request.channel, ".*");
  const auto huge = words({tcpq::MESSAGE_TYPE_PUBLISH, 1}, "A");
  auto huge_data = huge;
  const auto len = words({tcpq::MAX_DATA_BYTES + 1});
  huge_data.insert(huge_data.end(), len.begin(), len.end());
  EXPECT_EQ(parseRequest(huge_data.data(), huge_data.size(), true).status, ParseResult::Bad);
  const auto unknown = words({9, 0});
  EXPECT_EQ(parseRequest(unknown.data(), unknown.size(), true).bad_value, 9u);
  const auto long_channel = words({tcpq::MESSAGE_TYPE_SUBSCRIBE, tcpq::MAX_CHANNEL_BYTES + 1});
  EXPECT_EQ(parseRequest(long_channel.data(), long_channel.size(), true).status, ParseResult::Bad);
}
}  // namespace
