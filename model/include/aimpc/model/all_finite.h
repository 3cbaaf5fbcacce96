// allFinite(m): whether no coefficient of m is NaN or infinite, the answer of Eigen's
// DenseBase::allFinite() as one vectorized reduction (that one compares coefficient by
// coefficient and took about 5 % of an MPC update): x - x is +0 for every finite x and NaN for
// an infinite or NaN one, and a sum of zeros is exactly 0 while a NaN term makes it NaN.
#pragma once

#include <Eigen/Core>

namespace aimpc::model {

template <class Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& m) {
  return (m - m).sum() == 0.0;  // empty: 0, finite
}

}  // namespace aimpc::model
