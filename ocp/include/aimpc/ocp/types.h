// Common Eigen aliases of the optimal-control layer. Vectors are column vectors; x is the
// state (size nx), u the input (size nu), t absolute time [s].
#pragma once

#include <Eigen/Core>

namespace aimpc::ocp {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;
using MatrixRef = Eigen::Ref<Eigen::MatrixXd>;

}  // namespace aimpc::ocp
