// model::allFinite against Eigen's DenseBase::allFinite over every kind of coefficient, in
// dynamic and fixed sizes, whole matrices and blocks.
#include "aimpc/model/all_finite.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace aimpc::model {
namespace {

TEST(AllFinite, AgreesWithEigenForEveryKindOfCoefficient) {
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::denorm_min(),
                             -0.0};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1e300, 1e300);
  Eigen::MatrixXd m(16, 16);
  for (int trial = 0; trial < 200; ++trial) {
    for (int i = 0; i < m.size(); ++i)
      m.data()[i] = uni(rng);  // large finite values: their sum would overflow, x - x does not
    EXPECT_TRUE(allFinite(m));
    const int at = static_cast<int>(rng() % m.size());
    const double special = specials[trial % 7];
    m.data()[at] = special;
    EXPECT_EQ(allFinite(m), m.allFinite()) << "coefficient " << special << " at " << at;
    EXPECT_EQ(allFinite(m.bottomRows(8)), m.bottomRows(8).allFinite());
    EXPECT_EQ(allFinite(m.col(at / 16)), std::isfinite(special));
  }
}

TEST(AllFinite, EmptyAndFixedSize) {
  EXPECT_TRUE(allFinite(Eigen::MatrixXd(0, 3)));
  Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Ones();
  EXPECT_TRUE(allFinite(v));
  v[5] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(allFinite(v));
  EXPECT_TRUE(allFinite(v.head<5>()));
}

}  // namespace
}  // namespace aimpc::model
