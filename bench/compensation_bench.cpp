// Cost of one gravity compensation: libgravcomp against Simbody and Orocos KDL on the same robots
// and the same configurations.
//
// Robots: seeded random URDF chains (lib/testing/random_urdf.hpp, side branches stripped so that
// KDL's root-to-tip chain is the same robot) with N = 1, 3, 4, 5, 6, 7, 12, 20, 50 movable joints,
// all from one seed, so nested (the N-joint robot is the first N joints of the 50-joint one), and
// the RAVEN II left arm (N = 3). Per robot, one pool of kPoolSize random configurations
// within the joint limits, cycled through by every timed loop, and gravity (0, 0, -9.81).
//
// Benchmark names: comp/<robot>/N:<n>/<implementation>, implementation one of
//   gravcomp_fixed    gravcomp::compensation on Chain<double, N>
//   gravcomp_dynamic  the same on Chain<double, Dynamic>
//   gravcomp_exact    gravcomp::exactCompensation (rotating-base term, fixed N), with a rocking
//                     and turning base's sensor readings, one per configuration
//   gravcomp_poses    gravcomp::compensationFromPoses (fixed N) from link poses computed beforehand
//   simbody           gravcomp::simbody::SimbodyArm::gravityCompensation (J^T of gravity body forces)
//   kdl               KDL::ChainDynParam::JntToGravity (when KDL and kdl_parser were found)
// N = 3, 6, 7 (and Dynamic) are compiled into libgravcomp (extern templates); the other fixed N are
// instantiated in this file, so they can inline. N = 4 and 5 are there to show that difference.
// Diagnostics (diag/random/N:<n>/...): the sin/cos floor of the same configurations, as one
// fused sincos per joint (what compensation pays) and as two calls (forwardKinematics, exact);
// and gravcomp fixed-N on a smooth 1 kHz trajectory (gravcomp_fixed_smooth_q), where libm's
// data-dependent branches repeat from call to call as in a control loop.
//
// Before anything is timed, every implementation is checked on every configuration of the pool:
// max|a - ref| <= 1e-9 * max(1, max|ref|) against Simbody (and gravcomp against KDL); the exact
// rotating-base term against Simbody's inverse dynamics on the rocking, turning base. Any
// disagreement stops the program with exit code 2.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bench_support.hpp"
#include "gravcomp/batch.hpp"
#include "gravcomp/compensation.hpp"
#include "gravcomp/kinematics.hpp"
#include "gravcomp/rotating_base.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/urdf.hpp"

#ifdef GRAVCOMP_BENCH_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#endif

namespace {

using namespace gravcomp::bench;
using gravcomp::Dynamic;
using gravcomp::Status;

// The rocking + turning base the exact term is checked (and timed) on.
const std::vector<std::string> kRotatingMotion = {"rock axis=x min=-12 max=18 freq=0.7 pivot=[0.05,-0.1,0.2]",
                                                  "turn rate=0.4 radius=2"};

std::string caseName(const Robot& robot, const char* implementation) {
  return "comp/" + robot.label + "/N:" + std::to_string(robot.n) + "/" + implementation;
}

void check(const std::string& what, const Robot& robot, int k, const Eigen::VectorXd& a, const Eigen::VectorXd& ref) {
  const std::string problem = disagreement(a, ref);
  if (!problem.empty())
    abortBench(what + " disagree on robot " + robot.label + " N=" + std::to_string(robot.n) + " (" + robot.urdf_path +
               "), configuration " + std::to_string(k) + ":\n    " + problem);
}

void checkStatus(Status status, const std::string& what, const Robot& robot) {
  if (status != Status::Ok)
    abortBench(what + " returned status '" + gravcomp::toString(status) + "' on robot " + robot.label + " N=" +
               std::to_string(robot.n));
}

// Everything shared by one robot's benchmarks. Lives until the program ends.
struct Prepared {
  Robot robot;
  gravcomp::ChainSpec spec;
  std::vector<Eigen::VectorXd> pool;
  std::vector<Eigen::VectorXd> reference;          // Simbody, still base, kGravity
  std::vector<gravcomp::BaseSensorReadings<double>> rotating_state;  // sensor readings, rocking base
  std::vector<Eigen::VectorXd> rotating_reference;  // Simbody hold torques, rocking base
  std::unique_ptr<gravcomp::simbody::SimbodyArm> simbody;
#ifdef GRAVCOMP_BENCH_HAVE_KDL
  KDL::Chain kdl_chain;
  std::unique_ptr<KDL::ChainDynParam> kdl;
  std::vector<KDL::JntArray> kdl_pool;
  std::vector<Eigen::VectorXd> kdl_reference;
#endif
};

std::vector<std::unique_ptr<Prepared>> g_prepared;  // keeps the captured state alive

// --- the cases -----------------------------------------------------------------------------------

Prepared& prepare(const Robot& robot) {
  auto p = std::make_unique<Prepared>();
  p->robot = robot;
  gravcomp::UrdfOptions options;
  options.tip = robot.tip;
  p->spec = gravcomp::specFromUrdfFile(robot.urdf_path, options);
  const int n = static_cast<int>(p->spec.joints.size());
  if (n != robot.n) abortBench(robot.urdf_path + ": gravcomp found " + std::to_string(n) + " joints, expected " + std::to_string(robot.n));
  p->pool = configurationPool(p->spec, robot.seed);

  // Simbody, on a still base: the ground truth.
  gravcomp::simbody::HarnessOptions harness_options;
  harness_options.tip = robot.tip;
  harness_options.gravity = -kGravity.z();
  p->simbody = std::make_unique<gravcomp::simbody::SimbodyArm>(robot.urdf_path, gravcomp::simbody::parseMotion("still"), harness_options);
  if (p->simbody->jointCount() != n) abortBench(robot.urdf_path + ": Simbody found " + std::to_string(p->simbody->jointCount()) + " joints");
  for (int i = 0; i < n; ++i)
    if (p->simbody->jointNames()[static_cast<std::size_t>(i)] != p->spec.joints[static_cast<std::size_t>(i)].name)
      abortBench(robot.urdf_path + ": Simbody and gravcomp order the joints differently");
  for (int k = 0; k < kPoolSize; ++k) {
    Eigen::VectorXd tau(n);
    p->simbody->gravityCompensation(0.0, p->pool[static_cast<std::size_t>(k)], tau);
    // Simbody against itself: its J^T gravity must equal its inverse dynamics on a still base.
    check("Simbody gravityCompensation and Simbody holdTorque", robot, k, tau,
          p->simbody->holdTorque(0.0, p->pool[static_cast<std::size_t>(k)]));
    p->reference.push_back(tau);
  }

  // A rocking, turning base: sensor readings and hold torques for the exact rotating-base term.
  {
    gravcomp::simbody::SimbodyArm rocking(robot.urdf_path, gravcomp::simbody::parseMotions(kRotatingMotion), harness_options);
    for (int k = 0; k < kPoolSize; ++k) {
      const double t = 0.0371 * k;
      const gravcomp::simbody::SensorReading reading = rocking.sensor(t, gravcomp::simbody::SensorMount{});  // at B's origin, B's axes
      gravcomp::BaseSensorReadings<double> state;
      state.specific_force = reading.specific_force;
      state.angular_velocity = reading.angular_velocity;
      state.angular_acceleration = reading.angular_acceleration;
      p->rotating_state.push_back(state);
      p->rotating_reference.push_back(rocking.holdTorque(t, p->pool[static_cast<std::size_t>(k)]));
    }
  }

  // gravcomp, Dynamic N.
  {
    const gravcomp::Chain<double, Dynamic> chain(p->spec);
    gravcomp::Workspace<double, Dynamic> ws(chain);
    for (int k = 0; k < kPoolSize; ++k) {
      Eigen::VectorXd tau(n);
      checkStatus(gravcomp::compensation(chain, ws, p->pool[static_cast<std::size_t>(k)], kGravity, tau), "compensation (Dynamic)", robot);
      check("gravcomp (Dynamic N) and Simbody", robot, k, tau, p->reference[static_cast<std::size_t>(k)]);
    }
  }

#ifdef GRAVCOMP_BENCH_HAVE_KDL
  {
    const std::string xml = gravcomp::readUrdfText(robot.urdf_path);  // the file the loader read above, read as it reads one
    KDL::Tree tree;
    if (!kdl_parser::treeFromString(xml, tree)) abortBench("kdl_parser cannot read " + robot.urdf_path);
    if (!tree.getChain(p->spec.base_name, robot.tip, p->kdl_chain))
      abortBench("KDL: no chain from '" + p->spec.base_name + "' to '" + robot.tip + "' in " + robot.urdf_path);
    // No side branches may be lost: the tree must be exactly the root-to-tip chain.
    if (tree.getNrOfSegments() != p->kdl_chain.getNrOfSegments())
      abortBench("KDL: " + robot.urdf_path + " has segments off the root-to-tip chain (" + std::to_string(tree.getNrOfSegments()) +
                 " in the tree, " + std::to_string(p->kdl_chain.getNrOfSegments()) + " in the chain)");
    if (static_cast<int>(p->kdl_chain.getNrOfJoints()) != n)
      abortBench("KDL: the chain has " + std::to_string(p->kdl_chain.getNrOfJoints()) + " joints, expected " + std::to_string(n));
    int j = 0;
    for (const KDL::Segment& segment : p->kdl_chain.segments) {
      if (segment.getJoint().getType() == KDL::Joint::None) continue;
      if (segment.getJoint().getName() != p->spec.joints[static_cast<std::size_t>(j++)].name)
        abortBench("KDL and gravcomp order the joints differently in " + robot.urdf_path);
    }
    p->kdl = std::make_unique<KDL::ChainDynParam>(p->kdl_chain, KDL::Vector(kGravity.x(), kGravity.y(), kGravity.z()));
    for (int k = 0; k < kPoolSize; ++k) {
      KDL::JntArray q(static_cast<unsigned>(n)), tau(static_cast<unsigned>(n));
      q.data = p->pool[static_cast<std::size_t>(k)];
      if (p->kdl->JntToGravity(q, tau) < 0) abortBench("KDL JntToGravity failed on " + robot.urdf_path);
      check("KDL and Simbody", robot, k, tau.data, p->reference[static_cast<std::size_t>(k)]);
      p->kdl_pool.push_back(q);
      p->kdl_reference.push_back(tau.data);
    }
  }
#endif
  g_prepared.push_back(std::move(p));
  return *g_prepared.back();
}

template <int N>
void registerFixed(const Prepared& p) {
  using Chain = gravcomp::Chain<double, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Poses = gravcomp::detail::PerJoint<typename Chain::Isometry, N>;
  struct Data {
    explicit Data(const gravcomp::ChainSpec& spec) : chain(spec), ws(chain) {}
    Chain chain;
    gravcomp::Workspace<double, N> ws;
    std::vector<Vec> pool;
    std::vector<Poses> poses;
  };
  // shared_ptr: the benchmark lambdas below share it; heap-allocated because Chain<double, 50> is large.
  auto data = std::make_shared<Data>(p.spec);
  const Robot& robot = p.robot;
  for (int k = 0; k < kPoolSize; ++k) {
    const Vec q = p.pool[static_cast<std::size_t>(k)];
    data->pool.push_back(q);
    const Eigen::VectorXd& ref = p.reference[static_cast<std::size_t>(k)];
    Vec tau;
    checkStatus(gravcomp::compensation(data->chain, data->ws, q, kGravity, tau), "compensation (fixed N)", robot);
    check("gravcomp (fixed N) and Simbody", robot, k, tau, ref);
#ifdef GRAVCOMP_BENCH_HAVE_KDL
    check("gravcomp (fixed N) and KDL", robot, k, tau, p.kdl_reference[static_cast<std::size_t>(k)]);
#endif
    // The controller's link poses, computed outside the timed loop.
    checkStatus(gravcomp::forwardKinematics(data->chain, data->ws, q), "forwardKinematics", robot);
    Poses poses{};
    gravcomp::detail::sizePerJoint<typename Chain::Isometry, N>(poses, N);
    checkStatus(gravcomp::linkPoses(data->chain, data->ws, poses), "linkPoses", robot);
    checkStatus(gravcomp::compensationFromPoses(data->chain, poses, kGravity, tau), "compensationFromPoses", robot);
    check("gravcomp compensationFromPoses and Simbody", robot, k, tau, ref);
    data->poses.push_back(poses);
    // Exact term: on a still base it must be G(q, g); on the rocking base, Simbody's hold torque.
    gravcomp::BaseSensorReadings<double> still;
    still.specific_force = -kGravity;
    checkStatus(gravcomp::exactCompensation(data->chain, data->ws, q, still, tau), "exactCompensation", robot);
    check("gravcomp exactCompensation (still base) and Simbody", robot, k, tau, ref);
    checkStatus(gravcomp::exactCompensation(data->chain, data->ws, q, p.rotating_state[static_cast<std::size_t>(k)], tau),
                "exactCompensation", robot);
    check("gravcomp exactCompensation (rocking, turning base) and Simbody holdTorque", robot, k, tau,
          p.rotating_reference[static_cast<std::size_t>(k)]);
  }

  // Diagnostic: the same call on a smooth 1 kHz trajectory instead of the random pool.
  if (robot.label == "random" && robot.n >= 3) {
    auto trajectory = std::make_shared<std::vector<Vec>>();
    const std::vector<Eigen::VectorXd> path = trajectoryPool(p.spec, robot.seed);
    for (int k = 0; k < kPoolSize; ++k) {
      const Vec q = path[static_cast<std::size_t>(k)];
      Vec tau;
      Eigen::VectorXd ref(N);
      p.simbody->gravityCompensation(0.0, path[static_cast<std::size_t>(k)], ref);
      checkStatus(gravcomp::compensation(data->chain, data->ws, q, kGravity, tau), "compensation (fixed N)", robot);
      check("gravcomp (fixed N) and Simbody on the smooth trajectory", robot, k, tau, ref);
      trajectory->push_back(q);
    }
    benchmark::RegisterBenchmark(("diag/random/N:" + std::to_string(N) + "/gravcomp_fixed_smooth_q").c_str(),
                                 [data, trajectory](benchmark::State& state) {
      Vec tau = Vec::Zero();
      int k = 0;
      for (auto _ : state) {
        Status status = gravcomp::compensation(data->chain, data->ws, (*trajectory)[static_cast<std::size_t>(k)], kGravity, tau);
        benchmark::DoNotOptimize(status);
        benchmark::DoNotOptimize(tau);
        benchmark::ClobberMemory();
        k = (k + 1) & kPoolMask;
      }
    });
  }

  int revolute = 0;
  for (int i = 0; i < N; ++i) revolute += data->chain.jointType(i) == gravcomp::JointType::Revolute ? 1 : 0;
  benchmark::RegisterBenchmark(caseName(robot, "gravcomp_fixed").c_str(), [data, revolute](benchmark::State& state) {
    Vec tau = Vec::Zero();
    int k = 0;
    for (auto _ : state) {
      Status status = gravcomp::compensation(data->chain, data->ws, data->pool[static_cast<std::size_t>(k)], kGravity, tau);
      benchmark::DoNotOptimize(status);
      benchmark::DoNotOptimize(tau);
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
    state.counters["revolute_joints"] = revolute;  // revolute and continuous: the ones that need sin/cos
  });
  benchmark::RegisterBenchmark(caseName(robot, "gravcomp_exact").c_str(), [data, &p](benchmark::State& state) {
    Vec tau = Vec::Zero();
    int k = 0;
    for (auto _ : state) {
      Status status = gravcomp::exactCompensation(data->chain, data->ws, data->pool[static_cast<std::size_t>(k)],
                                                  p.rotating_state[static_cast<std::size_t>(k)], tau);
      benchmark::DoNotOptimize(status);
      benchmark::DoNotOptimize(tau);
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
  });
  benchmark::RegisterBenchmark(caseName(robot, "gravcomp_poses").c_str(), [data](benchmark::State& state) {
    Vec tau = Vec::Zero();
    int k = 0;
    for (auto _ : state) {
      Status status = gravcomp::compensationFromPoses(data->chain, data->poses[static_cast<std::size_t>(k)], kGravity, tau);
      benchmark::DoNotOptimize(status);
      benchmark::DoNotOptimize(tau);
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
  });
}

void registerCommon(const Prepared& p) {
  const Robot& robot = p.robot;
  auto chain = std::make_shared<gravcomp::Chain<double, Dynamic>>(p.spec);
  auto ws = std::make_shared<gravcomp::Workspace<double, Dynamic>>(*chain);
  benchmark::RegisterBenchmark(caseName(robot, "gravcomp_dynamic").c_str(), [chain, ws, &p](benchmark::State& state) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(chain->size());
    int k = 0;
    for (auto _ : state) {
      Status status = gravcomp::compensation(*chain, *ws, p.pool[static_cast<std::size_t>(k)], kGravity, tau);
      benchmark::DoNotOptimize(status);
      benchmark::DoNotOptimize(tau.data());
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
  });
  benchmark::RegisterBenchmark(caseName(robot, "simbody").c_str(), [&p](benchmark::State& state) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(p.robot.n);
    int k = 0;
    for (auto _ : state) {
      p.simbody->gravityCompensation(0.0, p.pool[static_cast<std::size_t>(k)], tau);
      benchmark::DoNotOptimize(tau.data());
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
  });
#ifdef GRAVCOMP_BENCH_HAVE_KDL
  benchmark::RegisterBenchmark(caseName(robot, "kdl").c_str(), [&p](benchmark::State& state) {
    KDL::JntArray tau(static_cast<unsigned>(p.robot.n));
    int k = 0;
    for (auto _ : state) {
      int result = p.kdl->JntToGravity(p.kdl_pool[static_cast<std::size_t>(k)], tau);
      benchmark::DoNotOptimize(result);
      benchmark::DoNotOptimize(tau.data.data());
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
  });
#endif
}

// The revolute (and continuous) joints: the ones gravcomp needs cos/sin of.
std::vector<int> revoluteJoints(const Prepared& p) {
  std::vector<int> out;
  for (int i = 0; i < p.robot.n; ++i)
    if (p.spec.joints[static_cast<std::size_t>(i)].type == gravcomp::JointType::Revolute) out.push_back(i);
  return out;
}

// Diagnostic: the trigonometric floor. One sin and one cos per revolute joint of the same
// configurations (GCC fuses the pair into one sincos call, as it does in gravcomp::compensation).
void registerTrigFloor(const Prepared& p) {
  benchmark::RegisterBenchmark(("diag/" + p.robot.label + "/N:" + std::to_string(p.robot.n) + "/sincos_only").c_str(),
                               [&p, joints = revoluteJoints(p)](benchmark::State& state) {
    std::vector<double> out(2 * joints.size());
    int k = 0;
    for (auto _ : state) {
      const Eigen::VectorXd& q = p.pool[static_cast<std::size_t>(k)];
      for (std::size_t i = 0; i < joints.size(); ++i) {
        const double x = q[joints[i]];  // one load, so the pair fuses (out could alias q)
        const double c = std::cos(x), s = std::sin(x);
        out[2 * i] = c;
        out[2 * i + 1] = s;
      }
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
  });
}

// Diagnostic: sin and cos of each revolute joint as two calls (what forwardKinematics and
// exactCompensation pay: their `revolute ? std::cos(q) : 1` / `revolute ? std::sin(q) : 0` pair is
// not fused into sincos). The volatile function pointers keep the compiler from fusing them here.
double (*volatile g_sin)(double) = static_cast<double (*)(double)>(std::sin);
double (*volatile g_cos)(double) = static_cast<double (*)(double)>(std::cos);

void registerTrigSeparate(const Prepared& p) {
  benchmark::RegisterBenchmark(("diag/" + p.robot.label + "/N:" + std::to_string(p.robot.n) + "/sin_and_cos_calls").c_str(),
                               [&p, joints = revoluteJoints(p)](benchmark::State& state) {
    std::vector<double> out(2 * joints.size());
    double (*const sin_fn)(double) = g_sin;
    double (*const cos_fn)(double) = g_cos;
    int k = 0;
    for (auto _ : state) {
      const Eigen::VectorXd& q = p.pool[static_cast<std::size_t>(k)];
      for (std::size_t i = 0; i < joints.size(); ++i) {
        out[2 * i] = cos_fn(q[joints[i]]);
        out[2 * i + 1] = sin_fn(q[joints[i]]);
      }
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
      k = (k + 1) & kPoolMask;
    }
  });
}

// compensationBatch over the whole pool in one call, per path this CPU has, double and float:
// batch/<robot>/N:<n>/<path>_<scalar>, with the configurations per call as a counter. Before
// timing, every configuration of every path is checked against the single call (1e-12 relative in
// double, 2e-4 in float).
// The batch paths this CPU has, each kernel once (Portable is SSE2's kernel on x86-64).
std::vector<gravcomp::BatchPath> batchPathsToTime() {
  std::vector<gravcomp::BatchPath> out;
  for (gravcomp::BatchPath path : {gravcomp::BatchPath::Sse2, gravcomp::BatchPath::Avx2, gravcomp::BatchPath::Avx512, gravcomp::BatchPath::Portable})
    if (gravcomp::batchPathAvailable(path) && !(path == gravcomp::BatchPath::Portable && !out.empty())) out.push_back(path);
  return out;
}

template <typename Scalar>
void registerBatchFor(const Prepared& p, gravcomp::BatchPath path) {
  const int n = p.robot.n;
  auto chain = std::make_shared<gravcomp::Chain<Scalar, Dynamic>>(p.spec);
  auto ws = std::make_shared<gravcomp::BatchWorkspace<Scalar>>(*chain);
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  auto q = std::make_shared<Mat>(n, kPoolSize);
  auto g = std::make_shared<Eigen::Matrix<Scalar, 3, Eigen::Dynamic>>(3, kPoolSize);
  auto tau = std::make_shared<Mat>(n, kPoolSize);
  for (int k = 0; k < kPoolSize; ++k) {
    q->col(k) = p.pool[static_cast<std::size_t>(k)].template cast<Scalar>();
    g->col(k) = kGravity.template cast<Scalar>();
  }
  const std::string label = std::string(gravcomp::batchPathName(path)) + (sizeof(Scalar) == 8 ? "_double" : "_float");
  checkStatus(gravcomp::compensationBatch(*chain, *ws, *q, *g, *tau, path), ("compensationBatch " + label).c_str(), p.robot);
  const gravcomp::Chain<double, Dynamic> single(p.spec);
  gravcomp::Workspace<double, Dynamic> single_ws(single);
  for (int k = 0; k < kPoolSize; ++k) {
    Eigen::VectorXd expected(n);
    checkStatus(gravcomp::compensation(single, single_ws, Eigen::VectorXd(q->col(k).template cast<double>()), kGravity, expected), "compensation", p.robot);
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    const double error = (tau->col(k).template cast<double>() - expected).cwiseAbs().maxCoeff() / scale;
    if (!(error <= (sizeof(Scalar) == 8 ? 1e-12 : 2e-4)))
      abortBench("compensationBatch (" + label + ") and the single call disagree by " + num(error) + " on " + p.robot.label + " N=" +
                 std::to_string(n) + ", configuration " + std::to_string(k));
  }
  benchmark::RegisterBenchmark(("batch/" + p.robot.label + "/N:" + std::to_string(n) + "/" + label).c_str(),
                               [chain, ws, q, g, tau, path](benchmark::State& state) {
                                 for (auto _ : state) {
                                   Status status = gravcomp::compensationBatch(*chain, *ws, *q, *g, *tau, path);
                                   benchmark::DoNotOptimize(status);
                                   benchmark::DoNotOptimize(tau->data());
                                   benchmark::ClobberMemory();
                                 }
                                 state.counters["configs"] = kPoolSize;
                               });
}

// regressorBatch over the pool on one path, checked first against gravityRegressor on every
// hold; and the single calls over the same pool, for the ratio.
void registerRegressorFor(const Prepared& p, gravcomp::BatchPath path) {
  const int n = p.robot.n, per_hold = gravcomp::kParametersPerLink * n;
  auto chain = std::make_shared<gravcomp::Chain<double, Dynamic>>(p.spec);
  auto ws = std::make_shared<gravcomp::BatchWorkspace<double>>(*chain);
  auto q = std::make_shared<Eigen::MatrixXd>(n, kPoolSize);
  auto g = std::make_shared<Eigen::Matrix3Xd>(3, kPoolSize);
  auto y = std::make_shared<Eigen::MatrixXd>(n, per_hold * kPoolSize);
  for (int k = 0; k < kPoolSize; ++k) {
    q->col(k) = p.pool[static_cast<std::size_t>(k)];
    g->col(k) = kGravity;
  }
  const std::string label = std::string(gravcomp::batchPathName(path)) + "_double";
  checkStatus(gravcomp::regressorBatch(*chain, *ws, *q, *g, *y, path), ("regressorBatch " + label).c_str(), p.robot);
  gravcomp::Workspace<double, Dynamic> single_ws(*chain);
  Eigen::MatrixXd expected(n, per_hold);
  for (int k = 0; k < kPoolSize; ++k) {
    checkStatus(gravcomp::gravityRegressor(*chain, single_ws, Eigen::VectorXd(q->col(k)), kGravity, expected), "gravityRegressor", p.robot);
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    const double error = (y->middleCols(per_hold * k, per_hold) - expected).cwiseAbs().maxCoeff() / scale;
    if (!(error <= 1e-12))
      abortBench("regressorBatch (" + label + ") and gravityRegressor disagree by " + num(error) + " on " + p.robot.label + " N=" +
                 std::to_string(n) + ", hold " + std::to_string(k));
  }
  benchmark::RegisterBenchmark(("regressor/" + p.robot.label + "/N:" + std::to_string(n) + "/" + label).c_str(),
                               [chain, ws, q, g, y, path](benchmark::State& state) {
                                 for (auto _ : state) {
                                   Status status = gravcomp::regressorBatch(*chain, *ws, *q, *g, *y, path);
                                   benchmark::DoNotOptimize(status);
                                   benchmark::DoNotOptimize(y->data());
                                   benchmark::ClobberMemory();
                                 }
                                 state.counters["configs"] = kPoolSize;
                               });
}

void registerRegressor(const Prepared& p) {
  const int n = p.robot.n, per_hold = gravcomp::kParametersPerLink * n;
  auto chain = std::make_shared<gravcomp::Chain<double, Dynamic>>(p.spec);
  auto ws = std::make_shared<gravcomp::Workspace<double, Dynamic>>(*chain);
  auto y = std::make_shared<Eigen::MatrixXd>(n, per_hold);
  benchmark::RegisterBenchmark(("regressor/" + p.robot.label + "/N:" + std::to_string(n) + "/single_double").c_str(),
                               [&p, chain, ws, y](benchmark::State& state) {
                                 for (auto _ : state) {
                                   for (int k = 0; k < kPoolSize; ++k) {
                                     Status status = gravcomp::gravityRegressor(*chain, *ws, p.pool[static_cast<std::size_t>(k)], kGravity, *y);
                                     benchmark::DoNotOptimize(status);
                                     benchmark::DoNotOptimize(y->data());
                                     benchmark::ClobberMemory();
                                   }
                                 }
                                 state.counters["configs"] = kPoolSize;
                               });
  for (gravcomp::BatchPath path : batchPathsToTime()) {
    registerRegressorFor(p, path);
  }
}

void registerBatch(const Prepared& p) {
  for (gravcomp::BatchPath path : batchPathsToTime()) {
    registerBatchFor<double>(p, path);
    registerBatchFor<float>(p, path);
  }
}

void registerRobot(const Robot& robot) {
  const Prepared& p = prepare(robot);
  switch (robot.n) {
    case 1: registerFixed<1>(p); break;
    case 3: registerFixed<3>(p); break;
    case 4: registerFixed<4>(p); break;
    case 5: registerFixed<5>(p); break;
    case 6: registerFixed<6>(p); break;
    case 7: registerFixed<7>(p); break;
    case 12: registerFixed<12>(p); break;
    case 20: registerFixed<20>(p); break;
    case 50: registerFixed<50>(p); break;
    default: abortBench("no fixed-N instantiation for N = " + std::to_string(robot.n));
  }
  registerCommon(p);
  if (robot.label == "raven" || robot.n == 3 || robot.n == 7 || robot.n == 50) registerBatch(p);
  if (robot.label == "raven" || robot.n == 3 || robot.n == 7) registerRegressor(p);
  if (robot.label == "raven") registerTrigFloor(p);  // the floor of the N = 3 goal on the RAVEN's own configurations
  if (robot.label == "random" && (robot.n == 3 || robot.n == 7 || robot.n == 50)) {
    registerTrigFloor(p);
    registerTrigSeparate(p);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    const std::string dir = GRAVCOMP_BENCH_URDF_DIR;
    std::filesystem::create_directories(dir);
    std::vector<Robot> robots;
    Robot raven;
    raven.label = "raven";
    raven.n = 3;
    raven.urdf_path = GRAVCOMP_RAVEN_LEFT_URDF;
    raven.tip = "tool_tip";
    raven.seed = 3u;
    robots.push_back(raven);
    for (int n : {1, 3, 4, 5, 6, 7, 12, 20, 50}) robots.push_back(randomRobot(n, dir));
    for (const Robot& robot : robots) registerRobot(robot);
#ifdef GRAVCOMP_BENCH_HAVE_KDL
    const char* compared = "gravcomp (fixed, Dynamic, poses, exact), Simbody and KDL";
#else
    const char* compared = "gravcomp (fixed, Dynamic, poses, exact) and Simbody (KDL not built)";
#endif
    const std::string agreement = std::to_string(robots.size()) + " robots x " + std::to_string(kPoolSize) +
                                  " configurations: " + compared + " agree to 1e-9 relative (worst " +
                                  num(worstRelativeError()) + ")";
    std::fprintf(stderr, "gravcomp bench: %s\n", agreement.c_str());
    std::string paths;
    for (gravcomp::BatchPath path : batchPathsToTime()) paths += (paths.empty() ? "" : ", ") + std::string(gravcomp::batchPathName(path));
    std::fprintf(stderr, "gravcomp bench: compensationBatch (double, float) and regressorBatch agree with the single calls on every "
                 "pool configuration, on every path here: %s\n", paths.c_str());
    benchmark::AddCustomContext("gravcomp_agreement", agreement);
    benchmark::AddCustomContext("gravcomp_batch_path", gravcomp::batchPathName(gravcomp::bestBatchPath()));
  } catch (const std::exception& e) {
    abortBench(std::string("set-up failed: ") + e.what());
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
