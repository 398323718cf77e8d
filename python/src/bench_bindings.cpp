// Timing support for bench/python_bench.py: the C++ calls the binding wraps, timed in C++ on the
// same arm and the same arrays, so that the binding's own cost per call is the difference.
// Not part of the API (underscored names).

#include <algorithm>
#include <chrono>
#include <vector>

#include "arm.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "gravcomp/batch.hpp"
#include "gravcomp/compensation.hpp"

namespace gravcomp::python {
namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// ns per compensation() call over the rows of Q and G, the median of `rounds` passes.
double timeCompensation(const Arm& arm, nb::handle q_in, nb::handle g_in, int rounds) {
  const int n = arm.size();
  const MatrixArg q(q_in, "_time_compensation", "Q", -1, n, false, false);
  const MatrixArg g(g_in, "_time_compensation", "G", q.rows(), 3, false, false);
  Workspace<double, Dynamic> ws(arm.chain());
  Eigen::VectorXd tau(n);
  std::vector<double> per_call;
  double sink = 0.0;
  for (int round = 0; round < std::max(rounds, 1); ++round) {
    const auto start = Clock::now();
    for (Eigen::Index k = 0; k < q.rows(); ++k) {
      const Eigen::Map<const Eigen::VectorXd> qk(q.doubles() + k * n, n);
      const Eigen::Map<const Eigen::Vector3d> gk(g.doubles() + k * 3);
      (void)compensation(arm.chain(), ws, qk, gk, tau);
      sink += tau[0];
    }
    per_call.push_back(std::chrono::duration<double, std::nano>(Clock::now() - start).count() / static_cast<double>(q.rows()));
  }
  if (sink == 0.123456789) per_call.push_back(0.0);  // keeps the loop from being optimized away
  return median(per_call);
}

// ns per configuration of compensationBatch() on Q and G, the median of `rounds` calls.
double timeBatch(const Arm& arm, nb::handle q_in, nb::handle g_in, int rounds) {
  const int n = arm.size();
  const MatrixArg q(q_in, "_time_batch", "Q", -1, n, false, false);
  const MatrixArg g(g_in, "_time_batch", "G", q.rows(), 3, false, false);
  BatchWorkspace<double> ws(arm.chain());
  Eigen::MatrixXd tau(n, q.rows());
  const Eigen::Map<const Eigen::MatrixXd> q_map(q.doubles(), n, q.rows());
  const Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> g_map(g.doubles(), 3, q.rows());
  std::vector<double> per_configuration;
  for (int round = 0; round < std::max(rounds, 1); ++round) {
    const auto start = Clock::now();
    (void)compensationBatch(arm.chain(), ws, q_map, g_map, tau);
    per_configuration.push_back(std::chrono::duration<double, std::nano>(Clock::now() - start).count() / static_cast<double>(q.rows()));
  }
  return median(per_configuration);
}

}  // namespace

void bindBenchSupport(nb::module_& m) {
  m.def("_time_compensation", &timeCompensation, nb::arg("arm"), nb::arg("Q"), nb::arg("G"), nb::arg("rounds"));
  m.def("_time_batch", &timeBatch, nb::arg("arm"), nb::arg("Q"), nb::arg("G"), nb::arg("rounds"));
}

}  // namespace gravcomp::python
