// gravcomp-envelope as a user runs it, against an independent brute force: compensation() at
// random configurations in the joint ranges times random base states built from the bounds' own
// description (a tilt about a random horizontal axis, vertical and horizontal accelerations), for
// the RAVEN and a random 6-joint URDF (closed forms of envelope.hpp: test/core/envelope_test.cpp). The reported configuration and apparent gravity reproduce the reported
// torque, the reported base state is one the bounds allow and gives that gravity, and no brute
// force sample beats the report. Bad arguments are one line and exit 2.
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"
#include "random_urdf.hpp"
#include "tool_run.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
constexpr double kDeg = M_PI / 180.0;
constexpr double kG = gravcomp::kStandardGravity;

gravcomp_test::ToolRun envelope(const std::string& args) { return gravcomp_test::runTool(GRAVCOMP_ENVELOPE_EXE, args, 120); }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// One joint's entry of the JSON file, read by key.
struct Entry {
  std::string text;
  double number(const std::string& key) const {
    const std::size_t at = text.find("\"" + key + "\": ");
    return at == std::string::npos ? NAN : std::stod(text.substr(at + key.size() + 4));
  }
  Eigen::VectorXd array(const std::string& key) const {
    std::vector<double> values;
    std::size_t p = text.find("\"" + key + "\": [");
    if (p == std::string::npos) return {};
    p += key.size() + 5;
    while (text[p] != ']') {
      std::size_t used = 0;
      values.push_back(std::stod(text.substr(p), &used));
      p += used;
      while (text[p] == ',' || text[p] == ' ') ++p;
    }
    return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  }
};

std::vector<Entry> joints(const std::string& json) {
  std::vector<Entry> out;
  const std::size_t end = json.find("], \"motors\"");
  for (std::size_t at = json.find("{\"name\": "); at != std::string::npos && at < end; at = json.find("{\"name\": ", at + 1))
    out.push_back({json.substr(at, json.find('}', at) - at)});
  return out;
}

struct Bounds {
  double tilt, v_min, v_max, h_max;
};

// A random base state the bounds allow, and its apparent gravity in B.
Eigen::Vector3d randomGravity(std::mt19937_64& rng, const Bounds& b) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double heading = 2 * M_PI * unit(rng), tilt = b.tilt * std::sqrt(unit(rng));
  const double vertical = b.v_min + (b.v_max - b.v_min) * (unit(rng) < 0.3 ? std::round(unit(rng)) : unit(rng));
  const double across = 2 * M_PI * unit(rng), h = b.h_max * (unit(rng) < 0.5 ? 1.0 : std::sqrt(unit(rng)));
  const Eigen::Matrix3d r = Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(heading), std::sin(heading), 0)).toRotationMatrix();
  const Eigen::Vector3d a_world(h * std::cos(across), h * std::sin(across), vertical);
  return r.transpose() * (Eigen::Vector3d(0, 0, -kG) - a_world);  // B -> world is r
}

// Checks one run's JSON against the chain it describes, and a brute force of `configurations` x
// `states` samples.
void confirm(const Chain<double, Dynamic>& chain, const std::string& json, const Bounds& b, int configurations, int states, unsigned seed) {
  const std::vector<Entry> entries = joints(json);
  ASSERT_EQ(static_cast<int>(entries.size()), chain.size()) << json;
  gravcomp::Workspace<double, Dynamic> ws(chain);
  Eigen::VectorXd tau(chain.size());
  for (int i = 0; i < chain.size(); ++i) {
    const Entry& e = entries[static_cast<std::size_t>(i)];
    EXPECT_NE(e.text.find("\"name\": \"" + chain.jointNames()[static_cast<std::size_t>(i)] + "\""), std::string::npos) << e.text;
    const Eigen::VectorXd q = e.array("q");
    const Eigen::VectorXd g = e.array("gravity_base");
    ASSERT_EQ(q.size(), chain.size());
    ASSERT_EQ(g.size(), 3);
    for (int j = 0; j < chain.size(); ++j) {
      EXPECT_GE(q[j], chain.lowerLimits()[j] - 1e-12);
      EXPECT_LE(q[j], chain.upperLimits()[j] + 1e-12);
    }
    // The reported configuration and gravity reproduce the reported torque.
    ASSERT_EQ(gravcomp::compensation(chain, ws, q, Eigen::Vector3d(g), tau), gravcomp::Status::Ok);
    const double worst = e.number("worst_torque");
    EXPECT_NEAR(std::abs(tau[i]), worst, 1e-9 * std::max(1.0, worst)) << "joint " << i;
    // The reported base state is allowed and gives the reported gravity.
    const double tilt = e.number("tilt_deg") * kDeg, vertical = e.number("vertical_acceleration");
    const Eigen::Vector3d axis = e.array("tilt_axis"), horizontal = e.array("horizontal_acceleration");
    EXPECT_LE(tilt, b.tilt + 1e-9);
    EXPECT_GE(vertical, b.v_min - 1e-9);
    EXPECT_LE(vertical, b.v_max + 1e-9);
    EXPECT_LE(horizontal.norm(), b.h_max + 1e-9);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(tilt, axis.normalized()).toRotationMatrix();
    EXPECT_NEAR((r * horizontal).z(), 0.0, 1e-9) << "the horizontal acceleration is horizontal in the world";
    EXPECT_NEAR(std::abs(axis.z()), 0.0, 1e-9) << "the tilt axis is horizontal";
    const Eigen::Vector3d rebuilt = r.transpose() * (Eigen::Vector3d(0, 0, -kG) - (r * horizontal + Eigen::Vector3d(0, 0, vertical)));
    EXPECT_LT((rebuilt - g).norm(), 1e-9 * kG) << "joint " << i;
    // Level and still: no more than the worst case, and reproduced by its configuration.
    const double level = e.number("level_torque");
    EXPECT_LE(level, worst * (1 + 1e-12) + 1e-12);
    ASSERT_EQ(gravcomp::compensation(chain, ws, e.array("level_q"), Eigen::Vector3d(0, 0, -kG), tau), gravcomp::Status::Ok);
    EXPECT_NEAR(std::abs(tau[i]), level, 1e-9 * std::max(1.0, level));
  }
  // The brute force: nothing it finds is above the report. The compensation itself at each
  // sampled apparent gravity, not the tool's split into unit axes.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd brute = Eigen::VectorXd::Zero(chain.size());
  for (int k = 0; k < configurations; ++k) {
    Eigen::VectorXd q(chain.size());
    for (int j = 0; j < chain.size(); ++j) {
      const double lo = std::isfinite(chain.lowerLimits()[j]) ? chain.lowerLimits()[j] : -M_PI;
      const double hi = std::isfinite(chain.upperLimits()[j]) ? chain.upperLimits()[j] : M_PI;
      q[j] = lo + (hi - lo) * unit(rng);
    }
    for (int s = 0; s < states; ++s) {
      ASSERT_EQ(gravcomp::compensation(chain, ws, q, randomGravity(rng, b), tau), gravcomp::Status::Ok);
      brute = brute.cwiseMax(tau.cwiseAbs());
    }
  }
  for (int i = 0; i < chain.size(); ++i) {
    const double worst = entries[static_cast<std::size_t>(i)].number("worst_torque");
    EXPECT_LE(brute[i], worst * (1 + 1e-9)) << "joint " << i << ": the brute force found more";
    // The report is reproduced and allowed (above), so it is a lower bound of the truth too; the
    // brute force comes within sampling distance of it.
    EXPECT_GE(brute[i], 0.7 * worst) << "joint " << i << ": the brute force should come close";
  }
}

TEST(EnvelopeTool, RavenOnAShipMatchesABruteForce) {
  const std::string json = ::testing::TempDir() + "/raven_envelope.json", png = ::testing::TempDir() + "/raven_envelope.png";
  const auto r = envelope("--model raven-left --tilt-max 20 --accel-vertical -2,2 --accel-horizontal 3 --json " + json + " --plot " + png);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  for (const char* line : {"static holding only", "sweep: 4096 configurations (16 per joint, the full grid)", "joint 1 shoulder: worst",
                           "motor space", "motor 3: worst"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  std::ifstream figure(png, std::ios::binary);
  char magic[4] = {};
  figure.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  const Chain<double, Dynamic> chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  confirm(chain, readFile(json), {20 * kDeg, -2, 2, 3}, 6000, 300, 1);
}

TEST(EnvelopeTool, RandomSixJointUrdfMatchesABruteForce) {
  gravcomp::testing::RandomUrdfGenerator generator(61);
  const std::string urdf = gravcomp_test::writeTempFile("envelope6.urdf", generator.make(6).xml);
  const std::string json = ::testing::TempDir() + "/envelope6.json";
  const auto r = envelope("--urdf " + urdf + " --tilt-max 35 --accel-vertical -4,1.5 --accel-horizontal 2 --grid 8 --json " + json);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("sweep: 131072 configurations (Halton points"), std::string::npos) << r.out;
  const Chain<double, Dynamic> chain(gravcomp::specFromUrdfFile(urdf));
  confirm(chain, readFile(json), {35 * kDeg, -4, 1.5, 2}, 20000, 40, 2);
}

TEST(EnvelopeTool, APayloadRaisesTheWorstCaseAndIsReported) {
  const std::string json = ::testing::TempDir() + "/raven_payload.json";
  const auto plain = envelope("--model raven-left --tilt-max 10 --json " + json);
  ASSERT_EQ(plain.code, 0) << plain.err;
  const double without = joints(readFile(json))[1].number("worst_torque");
  const auto r = envelope("--model raven-left --tilt-max 10 --payload link3,0.5 --json " + json);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const std::vector<Entry> entries = joints(readFile(json));
  EXPECT_GT(entries[1].number("worst_torque"), without);
  EXPECT_DOUBLE_EQ(entries[1].number("payload_kg"), 0.5);
  // Reproduced with the payload at link3's origin.
  Chain<double, Dynamic> chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  ASSERT_EQ(chain.setPayload(2, 0.5, Eigen::Vector3d::Zero()), gravcomp::Status::Ok);
  const Eigen::VectorXd tau = gravcomp::compensation(chain, entries[1].array("q"), Eigen::Vector3d(entries[1].array("gravity_base")));
  EXPECT_NEAR(std::abs(tau[1]), entries[1].number("worst_torque"), 1e-9);

  // At the tool point.
  const auto at_tool = envelope("--model raven-left --tilt-max 10 --payload tool,0.5 --json " + json);
  ASSERT_EQ(at_tool.code, 0) << at_tool.err;
  const std::vector<Entry> tool = joints(readFile(json));
  const gravcomp::ChainSpec spec = gravcomp::raven::spec(gravcomp::raven::Arm::Left);
  Chain<double, Dynamic> with_tool(spec);
  ASSERT_EQ(with_tool.setPayload(2, 0.5, spec.tool_point), gravcomp::Status::Ok);
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXd t = gravcomp::compensation(with_tool, tool[i].array("q"), Eigen::Vector3d(tool[i].array("gravity_base")));
    if (tool[i].number("payload_kg") > 0) {
      EXPECT_NEAR(std::abs(t[i]), tool[i].number("worst_torque"), 1e-9) << i;
    }
  }
}

TEST(EnvelopeTool, BadArgumentsAreOneLineAndExitTwo) {
  const std::string dir = ::testing::TempDir();
  for (const std::string& args :
       {std::string("--model raven-left"), std::string("--model raven-left --tilt-max -5"), std::string("--model raven-left --tilt-max nan"),
        std::string("--model raven-left --tilt-max 91"), std::string("--model raven-left --tilt-max 10 --accel-vertical 2,-2"),
        std::string("--model raven-left --tilt-max 10 --accel-vertical nan,1"), std::string("--model raven-left --tilt-max 10 --accel-vertical 1"),
        std::string("--model raven-left --tilt-max 10 --accel-horizontal -1"), std::string("--model raven-left --tilt-max 10 --accel-horizontal inf"),
        std::string("--model raven-left --tilt-max 10 --payload link3,-1"), std::string("--model raven-left --tilt-max 10 --payload nowhere,1"),
        std::string("--model raven-left --tilt-max 10 --payload link3"), std::string("--model raven-left --tilt-max 10 --grid 1"),
        std::string("--model raven-left --tilt-max 10 --grid 2.5"), std::string("--model raven-left --tilt-max 10 --plot " + dir + "/x.jpg"),
        std::string("--model raven-left --tilt-max 10 --json /nonexistent-dir/x.json"), std::string("--model nobody --tilt-max 10"),
        std::string("--urdf /nonexistent.urdf --tilt-max 10"), std::string("--tilt-max 10"),
        std::string("--model raven-left --urdf x.urdf --tilt-max 10"), std::string("--model raven-left --tip x --tilt-max 10"),
        std::string("--model raven-left --tilt-max 10 --bogus 1"), std::string("--model raven-left --tilt-max 1e999"),
        std::string("--model raven-left --tilt-max 10 --json ''"), std::string("--model raven-left --tilt-max 10 --json /proc/gravcomp.json"),
        std::string("--model raven-left --tilt-max 10 --plot " + dir)}) {
    const auto r = envelope(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("gravcomp-envelope: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  }
}

}  // namespace
