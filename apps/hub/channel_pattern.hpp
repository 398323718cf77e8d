#pragma once
// LCM subscriptions are regular expressions that must match the whole channel name. std::regex
// backtracks: `(a*)*b` against 26 a's takes minutes. ChannelPattern compiles the subset of POSIX
// extended syntax LCM users write into a Thompson NFA and matches in O(pattern x channel) time,
// whatever the pattern:
//   literals, `.`, bracket classes `[abc]` `[a-z]` `[^...]`, `*` `+` `?`, `|`, `( )`, `\` escapes,
//   and `^` / `$` at the very ends (implied anyway).
// Anything else — counted repetition `{m,n}`, back-references, lookaround, a bad class or an
// unbalanced parenthesis — is refused, and the hub treats such a subscription as matching nothing.

#include <bitset>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gravcomp::hub {

class ChannelPattern {
 public:
  /// The pattern, compiled; nullopt with `why` set when it is outside the supported syntax.
  static std::optional<ChannelPattern> compile(std::string_view pattern, std::string& why);
  /// True when the pattern matches all of `channel`.
  bool matches(std::string_view channel) const;

 private:
  struct State {
    enum Kind { Byte, Split, Match } kind = Match;
    int klass = -1;  // Byte: index into classes_
    int out = -1, out1 = -1;
  };
  std::vector<State> states_;
  std::vector<std::bitset<256>> classes_;
  int start_ = -1;

  friend class PatternBuilder;
};

}  // namespace gravcomp::hub
