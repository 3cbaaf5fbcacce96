// Compile-time sizes for the solvers' small dense kernels (the Riccati step, riccati.h; the RK4
// Jacobians of a linear system, interval_model.h). At nx = 10-16 Eigen's dynamic-size products
// go through its blocked gemm, whose packing costs more than the arithmetic; with the sizes
// known at compile time the same code becomes unrolled vector products (the Riccati pass of the
// arm-less base 44 -> 26 us, measured with aimpc_kernels_benchmark). The shipped robots' sizes
// (nx states, nu inputs) get kernels of their own:
//   (16, 6) the ballbot manipulator, with or without its environment model; (10, 3) the
//   arm-less ballbot base; (8, 4) arm4.
// Any other size runs the same templates with Eigen::Dynamic (where a fixed size takes another
// branch, e.g. the Riccati step's H from its lower triangle, the results agree to rounding;
// tests/solver/riccati_test.cpp and interval_model_test.cpp check both).
#pragma once

#include <Eigen/Core>

namespace aimpc::solver {

// f.template operator()<NX, NU>() with (NX, NU) = (nx, nu) when they are one of the sizes
// above, else with (Eigen::Dynamic, Eigen::Dynamic). f: a lambda template<int NX, int NU>.
template <class F>
decltype(auto) withFixedSizes(int nx, int nu, F&& f) {
  if (nx == 16 && nu == 6) return f.template operator()<16, 6>();
  if (nx == 10 && nu == 3) return f.template operator()<10, 3>();
  if (nx == 8 && nu == 4) return f.template operator()<8, 4>();
  return f.template operator()<Eigen::Dynamic, Eigen::Dynamic>();
}

// The size of a stacked dimension (e.g. nx + nu): Eigen::Dynamic when either is.
constexpr int sumOfSizes(int a, int b) {
  return a == Eigen::Dynamic || b == Eigen::Dynamic ? Eigen::Dynamic : a + b;
}

// out = scale lhs rhs (noalias): a coefficient-based product when the sizes are fixed
// (unrolled), Eigen's gemm when dynamic.
template <class Out, class Lhs, class Rhs>
void smallProduct(Out&& out, double scale, const Lhs& lhs, const Rhs& rhs) {
  if constexpr (Lhs::RowsAtCompileTime != Eigen::Dynamic &&
                Rhs::ColsAtCompileTime != Eigen::Dynamic)
    out.noalias() = scale * lhs.lazyProduct(rhs);
  else
    out.noalias() = scale * lhs * rhs;
}
// out += lhs rhs, likewise.
template <class Out, class Lhs, class Rhs>
void smallProductAdd(Out&& out, const Lhs& lhs, const Rhs& rhs) {
  if constexpr (Lhs::RowsAtCompileTime != Eigen::Dynamic &&
                Rhs::ColsAtCompileTime != Eigen::Dynamic)
    out.noalias() += lhs.lazyProduct(rhs);
  else
    out.noalias() += lhs * rhs;
}

}  // namespace aimpc::solver
