// gravcomp-validate as a user runs it: the RAVEN default and a random URDF pass; bad input exits 2.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "random_urdf.hpp"

namespace {
struct CliRun {
  int code;
  std::string out;
};

CliRun run(const std::string& arguments) {
  const std::string command = GRAVCOMP_BINARY_DIR "/bin/gravcomp-validate " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string out;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(ValidateCli, RavenDefaultPassesAndPrintsTheTables) {
  const CliRun r = run("--poses 4");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| rock axis=x min=10 max=20 freq=1 | turning |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rocking base"), std::string::npos);
  EXPECT_NE(r.out.find("| y | 25 deg |"), std::string::npos);  // the RAVEN tilt table
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
}

TEST(ValidateCli, AnyUrdfAndACustomMotion) {
  gravcomp::testing::RandomUrdfGenerator generator(77);
  const std::string path = gravcomp::testing::RandomUrdfGenerator::write(generator.make(7), ::testing::TempDir() + "/validate7.urdf");
  const CliRun r = run("--urdf " + path + " --poses 3 --motion 'rock axis=[0,1,1] min=0 max=30 freq=0.7'");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| rock axis=[0,1,1] min=0 max=30 freq=0.7 | turning |"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("RAVEN II at home"), std::string::npos);  // only for the RAVEN arms
}

TEST(ValidateCli, BadInputExitsTwoWithOneLine) {
  for (const char* arguments : {"--urdf /nonexistent.urdf", "--motion wobble", "--poses 0", "--bogus 1",
                                "--scenario /nonexistent.txt"}) {
    const CliRun r = run(arguments);
    EXPECT_EQ(r.code, 2) << arguments << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << arguments << "\n" << r.out;
  }
}
}  // namespace
