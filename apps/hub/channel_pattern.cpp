#include "channel_pattern.hpp"

#include <cstdint>

namespace gravcomp::hub {
namespace {
// Tokens after parsing: a byte class, or an operator. Concatenation is explicit ('&').
struct Token {
  char op = 0;     // 0: a byte class; else one of ( ) | & * + ?
  int klass = -1;  // for a byte class
};

constexpr int kMaxPatternBytes = 256;  // as a channel name (tcpq_protocol.hpp)

int precedence(char op) {
  switch (op) {
    case '|': return 1;
    case '&': return 2;
    default: return 3;  // * + ? bind tightest and are applied at once in postfix
  }
}
}  // namespace

// Builds a ChannelPattern: tokenizing, the shunting-yard conversion to postfix, and Thompson's
// construction, all without recursion (a pattern of 4096 nested parentheses is just long).
class PatternBuilder {
 public:
  explicit PatternBuilder(ChannelPattern& p) : p_(p) {}

  bool tokenize(std::string_view s, std::vector<Token>& tokens, std::string& why) {
    std::size_t i = 0, end = s.size();
    if (i < end && s[i] == '^') ++i;
    if (end > i && s[end - 1] == '$' && !(end >= 2 && s[end - 2] == '\\')) --end;
    bool previous_is_operand = false;  // whether a concatenation goes before an operand
    auto operand = [&](int klass) {
      if (previous_is_operand) tokens.push_back({'&', -1});
      tokens.push_back({0, klass});
      previous_is_operand = true;
    };
    while (i < end) {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c == '\\') {
        if (i + 1 >= end) return fail(why, "a trailing backslash");
        const unsigned char e = static_cast<unsigned char>(s[i + 1]);
        if (e >= '1' && e <= '9') return fail(why, "back-references");
        operand(single(e));
        i += 2;
      } else if (c == '.') {
        std::bitset<256> any;
        any.set();
        operand(add(any));
        ++i;
      } else if (c == '[') {
        std::bitset<256> set;
        const std::size_t close = parseClass(s, i, end, set, why);
        if (close == 0) return false;
        operand(add(set));
        i = close + 1;
      } else if (c == '(') {
        if (i + 1 < end && s[i + 1] == '?') return fail(why, "(?...) groups");
        if (previous_is_operand) tokens.push_back({'&', -1});
        tokens.push_back({'(', -1});
        previous_is_operand = false;
        ++i;
      } else if (c == ')') {
        tokens.push_back({')', -1});
        previous_is_operand = true;
        ++i;
      } else if (c == '|') {
        tokens.push_back({'|', -1});
        previous_is_operand = false;
        ++i;
      } else if (c == '*' || c == '+' || c == '?') {
        if (!previous_is_operand) return fail(why, std::string("'") + char(c) + "' with nothing to repeat");
        tokens.push_back({static_cast<char>(c), -1});
        ++i;
      } else if (c == '{') {
        return fail(why, "counted repetition {m,n}");
      } else if (c == '^' || c == '$') {
        return fail(why, "'^' or '$' inside the pattern");
      } else {
        operand(single(c));
        ++i;
      }
    }
    return true;
  }

  // Shunting-yard: infix tokens to postfix.
  bool toPostfix(const std::vector<Token>& in, std::vector<Token>& out, std::string& why) {
    std::vector<Token> ops;
    for (const Token& t : in) {
      if (t.op == 0 || t.op == '*' || t.op == '+' || t.op == '?') {
        out.push_back(t);
      } else if (t.op == '(') {
        ops.push_back(t);
      } else if (t.op == ')') {
        while (!ops.empty() && ops.back().op != '(') {
          out.push_back(ops.back());
          ops.pop_back();
        }
        if (ops.empty()) return fail(why, "an unbalanced ')'");
        ops.pop_back();
      } else {  // | or &
        while (!ops.empty() && ops.back().op != '(' && precedence(ops.back().op) >= precedence(t.op)) {
          out.push_back(ops.back());
          ops.pop_back();
        }
        ops.push_back(t);
      }
    }
    while (!ops.empty()) {
      if (ops.back().op == '(') return fail(why, "an unbalanced '('");
      out.push_back(ops.back());
      ops.pop_back();
    }
    return true;
  }

  // Thompson's construction. A fragment is a start state and the list of dangling exits to patch.
  bool build(const std::vector<Token>& postfix, std::string& why) {
    struct Frag {
      int start;
      std::vector<std::pair<int, int>> exits;  // (state, 0 = out / 1 = out1)
    };
    std::vector<Frag> stack;
    auto patch = [&](const Frag& f, int to) {
      for (auto [state, which] : f.exits) (which ? p_.states_[state].out1 : p_.states_[state].out) = to;
    };
    auto newState = [&](ChannelPattern::State::Kind kind, int klass = -1) {
      p_.states_.push_back({kind, klass, -1, -1});
      return static_cast<int>(p_.states_.size()) - 1;
    };
    for (const Token& t : postfix) {
      if (t.op == 0) {
        const int s = newState(ChannelPattern::State::Byte, t.klass);
        stack.push_back({s, {{s, 0}}});
        continue;
      }
      if (t.op == '&' || t.op == '|') {
        if (stack.size() < 2) return fail(why, "an operator with a missing operand");
        Frag b = std::move(stack.back());
        stack.pop_back();
        Frag a = std::move(stack.back());
        stack.pop_back();
        if (t.op == '&') {
          patch(a, b.start);
          stack.push_back({a.start, std::move(b.exits)});
        } else {
          const int s = newState(ChannelPattern::State::Split);
          p_.states_[s].out = a.start;
          p_.states_[s].out1 = b.start;
          a.exits.insert(a.exits.end(), b.exits.begin(), b.exits.end());
          stack.push_back({s, std::move(a.exits)});
        }
        continue;
      }
      if (stack.empty()) return fail(why, "a repetition with nothing to repeat");
      Frag a = std::move(stack.back());
      stack.pop_back();
      const int s = newState(ChannelPattern::State::Split);
      p_.states_[s].out = a.start;
      if (t.op == '*') {
        patch(a, s);
        stack.push_back({s, {{s, 1}}});
      } else if (t.op == '+') {
        patch(a, s);
        stack.push_back({a.start, {{s, 1}}});
      } else {  // ?
        a.exits.push_back({s, 1});
        stack.push_back({s, std::move(a.exits)});
      }
    }
    const int match = newState(ChannelPattern::State::Match);
    if (stack.empty()) {  // the empty pattern matches the empty channel only
      p_.start_ = match;
      return true;
    }
    if (stack.size() != 1) return fail(why, "a malformed pattern");
    patch(stack.back(), match);
    p_.start_ = stack.back().start;
    return true;
  }

 private:
  static bool fail(std::string& why, std::string text) {
    why = std::move(text);
    return false;
  }
  int add(const std::bitset<256>& set) {
    p_.classes_.push_back(set);
    return static_cast<int>(p_.classes_.size()) - 1;
  }
  int single(unsigned char c) {
    std::bitset<256> set;
    set.set(c);
    return add(set);
  }
  // A bracket class starting at s[open] == '['; returns the index of its ']' or 0 on error.
  std::size_t parseClass(std::string_view s, std::size_t open, std::size_t end, std::bitset<256>& set, std::string& why) {
    std::size_t i = open + 1;
    bool negate = false;
    if (i < end && s[i] == '^') {
      negate = true;
      ++i;
    }
    bool first = true;
    for (; i < end; ++i) {
      unsigned char c = static_cast<unsigned char>(s[i]);
      if (c == ']' && !first) break;
      first = false;
      if (c == '[' && i + 1 < end && (s[i + 1] == ':' || s[i + 1] == '=' || s[i + 1] == '.')) {
        fail(why, "named classes like [:alpha:]");
        return 0;
      }
      if (c == '\\' && i + 1 < end) c = static_cast<unsigned char>(s[++i]);
      if (i + 2 < end && s[i + 1] == '-' && s[i + 2] != ']') {
        unsigned char hi = static_cast<unsigned char>(s[i + 2]);
        i += 2;
        if (hi == '\\' && i + 1 < end) hi = static_cast<unsigned char>(s[++i]);
        if (hi < c) {
          fail(why, "a reversed range in a class");
          return 0;
        }
        for (unsigned v = c; v <= hi; ++v) set.set(v);
      } else {
        set.set(c);
      }
    }
    if (i >= end) {
      fail(why, "an unterminated '['");
      return 0;
    }
    if (negate) set.flip();
    return i;
  }

  ChannelPattern& p_;
};

std::optional<ChannelPattern> ChannelPattern::compile(std::string_view pattern, std::string& why) {
  if (pattern.size() > kMaxPatternBytes) {
    why = "longer than " + std::to_string(kMaxPatternBytes) + " bytes";
    return std::nullopt;
  }
  ChannelPattern p;
  PatternBuilder builder(p);
  std::vector<Token> infix, postfix;
  if (!builder.tokenize(pattern, infix, why) || !builder.toPostfix(infix, postfix, why) || !builder.build(postfix, why))
    return std::nullopt;
  return p;
}

// The NFA simulation: the set of live states, advanced one byte at a time; splits are followed
// with an explicit stack, and each state enters a set at most once per step.
bool ChannelPattern::matches(std::string_view channel) const {
  const std::size_t n = states_.size();
  std::vector<int> current, next, pending;
  std::vector<std::uint32_t> seen(n, 0);
  std::uint32_t generation = 0;
  auto addClosure = [&](int from, std::vector<int>& set) {
    pending.push_back(from);
    while (!pending.empty()) {
      const int s = pending.back();
      pending.pop_back();
      if (s < 0 || seen[static_cast<std::size_t>(s)] == generation) continue;
      seen[static_cast<std::size_t>(s)] = generation;
      const State& st = states_[static_cast<std::size_t>(s)];
      if (st.kind == State::Split) {
        pending.push_back(st.out1);
        pending.push_back(st.out);
      } else {
        set.push_back(s);
      }
    }
  };
  ++generation;
  addClosure(start_, current);
  for (const char ch : channel) {
    const auto byte = static_cast<unsigned char>(ch);
    ++generation;
    next.clear();
    for (const int s : current) {
      const State& st = states_[static_cast<std::size_t>(s)];
      if (st.kind == State::Byte && classes_[static_cast<std::size_t>(st.klass)].test(byte)) addClosure(st.out, next);
    }
    current.swap(next);
    if (current.empty()) return false;
  }
  for (const int s : current)
    if (states_[static_cast<std::size_t>(s)].kind == State::Match) return true;
  return false;
}

}  // namespace gravcomp::hub
