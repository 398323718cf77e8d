#pragma once
// Link counts for typed test suites: the template N a chain is compiled with, the number of links
// it gets (equal to N when N is fixed) and a seed of its own, so one test body covers every size.

#include <cstdint>

#include <gtest/gtest.h>

#include "gravcomp/types.hpp"

namespace gravcomp_test {

template <int N, int Links = N>
struct ChainSize {
  static_assert(N == gravcomp::Dynamic || N == Links, "a fixed N has exactly N links");
  static constexpr int kN = N;
  static constexpr int kLinks = Links;
  static constexpr std::uint64_t kSeed = 1000u + 37u * static_cast<std::uint64_t>(Links) + (N == gravcomp::Dynamic ? 7u : 0u);
};

/// The sizes the library compiles in (3, 6, 7, Dynamic) and a long Dynamic chain.
using CompiledSizes = ::testing::Types<ChainSize<3>, ChainSize<6>, ChainSize<7>, ChainSize<gravcomp::Dynamic, 9>,
                                       ChainSize<gravcomp::Dynamic, 50>>;

/// Names the sizes in test names: N3, N7, Dynamic9, ...
struct ChainSizeName {
  template <typename T>
  static std::string GetName(int) {
    return (T::kN == gravcomp::Dynamic ? "Dynamic" : "N") + std::to_string(T::kLinks);
  }
};

}  // namespace gravcomp_test
