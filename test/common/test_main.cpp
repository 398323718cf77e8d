// The main of every test program: each test process gets a temporary directory of its own,
// removed when it ends, so tests that write files under ::testing::TempDir() or
// std::filesystem::temp_directory_path() cannot collide when ctest runs them in parallel or two
// runs overlap, and leave nothing behind.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/gravcomp_test_XXXXXX";
  const char* dir = mkdtemp(pattern.data());
  if (dir) {  // googletest's TempDir() reads TEST_TMPDIR; the standard library and child processes TMPDIR
    setenv("TEST_TMPDIR", dir, 1);
    setenv("TMPDIR", dir, 1);
  }
  const int result = RUN_ALL_TESTS();
  if (dir) {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  return result;
}
