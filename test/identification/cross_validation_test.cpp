// crossValidate() against a leave-fold-out written here another way: a fresh MassIdentifier per
// fold fed hold by hold with addHold (no batch regressors), scored with the test's own predict().
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"
#include "truth_models.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::identification::Hold;

struct BruteForce {
  Eigen::VectorXd rms;
  double worst = 0.0;
};

BruteForce leaveFoldOut(const Chain<double, Dynamic>& nominal, const std::vector<Hold>& holds, int folds) {
  BruteForce out{Eigen::VectorXd::Zero(nominal.size()), 0.0};
  for (int fold = 0; fold < folds; ++fold) {
    gravcomp::identification::MassIdentifier<Dynamic> identifier(nominal);
    std::vector<const Hold*> tested;
    for (std::size_t k = 0; k < holds.size(); ++k) {
      if (static_cast<int>(k) % folds == fold) {
        tested.push_back(&holds[k]);
        continue;
      }
      EXPECT_EQ(identifier.addHold(holds[k].q, -holds[k].specific_force, holds[k].tau), gravcomp::Status::Ok);
    }
    const Eigen::VectorXd theta = identifier.solve().theta;
    for (const Hold* h : tested) {
      const Eigen::VectorXd e = gravcomp_test::predict(nominal, theta, h->q, -h->specific_force) - h->tau;
      EXPECT_TRUE(e.allFinite());
      out.rms += e.cwiseAbs2();
      for (int i = 0; i < e.size(); ++i) out.worst = std::max(out.worst, std::abs(e[i]));
    }
  }
  out.rms = (out.rms / static_cast<double>(holds.size())).cwiseSqrt();
  return out;
}

TEST(CrossValidation, MatchesALeaveFoldOutWrittenApart) {
  gravcomp_test::RandomChainGenerator random(101);
  const gravcomp::ChainSpec spec = random.chain(4);
  Chain<double, Dynamic> nominal(spec);
  const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(spec, random));
  // Noisy, so that each fold's model differs and the held-out error is not rounding.
  const std::vector<Hold> holds = gravcomp_test::makeHolds(truth, random, 37, 25 * M_PI / 180, 0.02);
  for (int folds : {2, 5, 7}) {
    SCOPED_TRACE(::testing::Message() << folds << " folds");
    const auto found = gravcomp::identification::crossValidate(nominal, holds, {}, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), folds);
    const BruteForce expected = leaveFoldOut(nominal, holds, folds);
    EXPECT_EQ(found.folds, folds);
    ASSERT_EQ(found.rms.size(), 4);
    ASSERT_TRUE(std::isfinite(found.worst));
    EXPECT_GT(expected.worst, 1e-3);  // the noise shows
    EXPECT_NEAR(found.worst, expected.worst, 1e-9 * expected.worst);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(found.rms[i], expected.rms[i], 1e-9 * expected.rms[i]) << "joint " << i;
  }
}

TEST(CrossValidation, TooFewFoldsOrHoldsAreArgumentErrors) {
  gravcomp_test::RandomChainGenerator random(102);
  Chain<double, Dynamic> chain(random.chain(3));
  const std::vector<Hold> holds = gravcomp_test::makeHolds(chain, random, 4, 0.3);
  const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
  EXPECT_THROW(gravcomp::identification::crossValidate(chain, holds, {}, level, Eigen::Vector3d::Zero(), 1), gravcomp::ArgumentError);
  EXPECT_THROW(gravcomp::identification::crossValidate(chain, holds, {}, level, Eigen::Vector3d::Zero(), 5), gravcomp::ArgumentError);
  EXPECT_NO_THROW(gravcomp::identification::crossValidate(chain, holds, {}, level, Eigen::Vector3d::Zero(), 4));
}

}  // namespace
