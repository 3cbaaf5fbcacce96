#include "aimpc/solver/interval_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aimpc/model/all_finite.h"
#include "aimpc/solver/fixed_sizes.h"

namespace aimpc::solver {

IntervalWorkspace::IntervalWorkspace(int nx, int nu)
    : rk4(nx, nu),
      xdot(nx),
      a_c(nx, nx),
      b_c(nx, nu),
      zoh(nx, nu),
      p2(nx, nx),
      p4(nx, nx),
      psi(nx, nx),
      bd_sub(nx, nu),
      bd_acc(nx, nu),
      phi_sub(nx, nx),
      gamma_sub(nx, nu) {}

namespace {

// |P|_1^(1/power) for P = A^power: Gelfand's bound on the spectral radius of A.
template <class P>
double gelfandBound(const P& p, double power) {
  return std::pow(p.cwiseAbs().colwise().sum().maxCoeff(), 1.0 / power);
}

// out = s A m, using A = [0 I; A_vq A_vv] when second_order (the top rows are m's bottom rows).
// Any Eigen matrices or maps: compile-time sizes take unrolled products (fixed_sizes.h).
template <class A, class M, class Out>
void scaledJacobianProduct(double s, const A& a, const M& m, bool second_order, Out&& out) {
  if (!second_order) {
    smallProduct(out, s, a, m);
    return;
  }
  constexpr int kNx = A::RowsAtCompileTime, kNv = kNx == Eigen::Dynamic ? kNx : kNx / 2;
  const Eigen::Index nv = a.rows() / 2;
  out.template topRows<kNv>(nv) = s * m.template bottomRows<kNv>(nv);
  smallProduct(out.template bottomRows<kNv>(nv), s, a.template bottomRows<kNv>(nv), m);
}

// rk4JacobiansOfLinearWithBound with compile-time sizes (fixed_sizes.h; Eigen::Dynamic: any).
template <int NX, int NU>
double rk4JacobiansOfLinearWithBoundSized(const Eigen::MatrixXd& a_c, const Eigen::MatrixXd& b_c,
                                          double hs, IntervalWorkspace& w, double enough,
                                          ocp::MatrixRef ad_ref, ocp::MatrixRef bd_ref) {
  using MatXX = Eigen::Matrix<double, NX, NX>;
  using MatXU = Eigen::Matrix<double, NX, NU>;
  using Stride = Eigen::OuterStride<>;
  constexpr int kNv = NX == Eigen::Dynamic ? NX : NX / 2;
  const Eigen::Index nx = a_c.rows(), nu = b_c.cols(), nv = nx / 2;
  // the workspace is for (nx, nu): the maps below do not resize it
  eigen_assert(w.p2.rows() == nx && w.p2.cols() == nx && w.psi.rows() == nx && w.p4.rows() == nx &&
               w.phi_sub.rows() == nx && ad_ref.rows() == nx && bd_ref.cols() == nu);
  const Eigen::Map<const MatXX> a(a_c.data(), nx, nx);
  const Eigen::Map<const MatXU> b(b_c.data(), nx, nu);
  Eigen::Map<MatXX> p2(w.p2.data(), nx, nx), p3(w.psi.data(), nx, nx), p4(w.p4.data(), nx, nx),
      psi(w.phi_sub.data(), nx, nx);
  Eigen::Map<MatXX, 0, Stride> ad(ad_ref.data(), nx, nx, Stride(ad_ref.outerStride()));
  Eigen::Map<MatXU, 0, Stride> bd(bd_ref.data(), nx, nu, Stride(bd_ref.outerStride()));
  const bool second_order = isSecondOrder(a_c) && (b_c.topRows(nv).array() == 0.0).all();
  // powers of A: A^2, A^3, A^4; the bound from A^2, A^4 and, if needed, A^8
  scaledJacobianProduct(1.0, a, a, second_order, p2);
  scaledJacobianProduct(1.0, a, p2, second_order, p3);
  scaledJacobianProduct(1.0, a, p3, second_order, p4);
  double rho = gelfandBound(p2, 2.0);
  if (rho > enough) rho = gelfandBound(p4, 4.0);
  if (rho > enough) {
    smallProduct(psi, 1.0, p4, p4);
    rho = gelfandBound(psi, 8.0);
  }
  // Phi = I + X + X^2/2 + X^3/6 + X^4/24 and Psi = I + X/2 + X^2/6 + X^3/24 (X = hs A);
  // Gamma = hs Psi B
  const double h2 = hs * hs, h3 = h2 * hs, h4 = h3 * hs;
  ad = hs * a + (h2 / 2.0) * p2 + (h3 / 6.0) * p3 + (h4 / 24.0) * p4;
  ad.diagonal().array() += 1.0;
  psi = (hs / 2.0) * a + (h2 / 6.0) * p2 + (h3 / 24.0) * p3;
  psi.diagonal().array() += 1.0;
  if (second_order)
    smallProduct(bd, hs, psi.template rightCols<kNv>(nv), b.template bottomRows<kNv>(nv));
  else
    smallProduct(bd, hs, psi, b);
  return model::allFinite(ad) && model::allFinite(bd) ? rho
                                                      : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double spectralRadiusBound(const Eigen::MatrixXd& a, IntervalWorkspace& w, double enough) {
  // |A^2k|^(1/2k) <= |A^k|^(1/k) (a submultiplicative norm): each squaring can only tighten
  scaledJacobianProduct(1.0, a, a, isSecondOrder(a), w.p2);
  double bound = gelfandBound(w.p2, 2.0);
  if (bound <= enough) return bound;
  w.p4.noalias() = w.p2 * w.p2;
  bound = gelfandBound(w.p4, 4.0);
  if (bound <= enough) return bound;
  w.p2.noalias() = w.p4 * w.p4;  // A^8
  return gelfandBound(w.p2, 8.0);
}

bool isSecondOrder(const Eigen::MatrixXd& a) {
  const Eigen::Index nx = a.rows(), nv = nx / 2;
  if (nx == 0 || nx % 2 != 0 || a.cols() != nx) return false;
  return (a.topLeftCorner(nv, nv).array() == 0.0).all() && a.topRightCorner(nv, nv).isIdentity(0.0);
}

bool rk4JacobiansOfLinear(const Eigen::MatrixXd& a_c, const Eigen::MatrixXd& b_c, double h,
                          int substeps, IntervalWorkspace& w, ocp::MatrixRef ad,
                          ocp::MatrixRef bd) {
  const int n = std::max(1, substeps);
  const double hs = h / n;
  const Eigen::Index nv = a_c.rows() / 2;
  const bool second_order = isSecondOrder(a_c) && (b_c.topRows(nv).array() == 0.0).all();
  // p4 = X / 4 + I, p2 = X / 3 p4 + I, psi = X / 2 p2 + I, phi = X psi + I (into ad)
  w.p4 = (hs / 4.0) * a_c;
  w.p4.diagonal().array() += 1.0;
  scaledJacobianProduct(hs / 3.0, a_c, w.p4, second_order, w.p2);
  w.p2.diagonal().array() += 1.0;
  scaledJacobianProduct(hs / 2.0, a_c, w.p2, second_order, w.psi);
  w.psi.diagonal().array() += 1.0;
  if (second_order) {  // Gamma = hs psi B, B = [0; B_v]
    w.bd_sub.noalias() = hs * w.psi.rightCols(nv) * b_c.bottomRows(nv);
  } else {
    w.bd_sub.noalias() = hs * w.psi * b_c;
  }
  scaledJacobianProduct(hs, a_c, w.psi, second_order, w.p4);  // Phi - I
  w.p4.diagonal().array() += 1.0;
  ad = w.p4;
  bd = w.bd_sub;
  for (int i = 1; i < n; ++i) {  // bd <- Phi bd + Gamma, ad <- Phi ad
    w.bd_acc.noalias() = w.p4 * bd;
    bd = w.bd_acc + w.bd_sub;
    w.p2.noalias() = w.p4 * ad;
    ad = w.p2;
  }
  return model::allFinite(ad) && model::allFinite(bd);
}

double rk4JacobiansOfLinearWithBound(const Eigen::MatrixXd& a_c, const Eigen::MatrixXd& b_c,
                                     double hs, IntervalWorkspace& w, double enough,
                                     ocp::MatrixRef ad, ocp::MatrixRef bd) {
  return withFixedSizes(
      static_cast<int>(a_c.rows()), static_cast<int>(b_c.cols()), [&]<int NX, int NU>() {
        return rk4JacobiansOfLinearWithBoundSized<NX, NU>(a_c, b_c, hs, w, enough, ad, bd);
      });
}

bool linearizeInterval(const ocp::Dynamics& f, ocp::DynamicsData& data, Linearization method,
                       double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                       int substeps, IntervalWorkspace& w, Eigen::VectorXd* x_next,
                       ocp::MatrixRef ad, ocp::MatrixRef bd, double* stiffness,
                       double stiffness_enough, const Eigen::VectorXd* x_mid) {
  if (method == Linearization::kNodeRk4) {
    if (!f.linearize(data, t, x, u, w.xdot, w.a_c, w.b_c)) return false;
    if (stiffness) *stiffness = spectralRadiusBound(w.a_c, w, stiffness_enough);
    if (!rk4JacobiansOfLinear(w.a_c, w.b_c, h, substeps, w, ad, bd)) return false;
    return !x_next || rk4Integrate(f, data, t, x, u, h, substeps, w.rk4, *x_next);
  }
  if (method == Linearization::kMidpointRk4) {
    // Per substep i: (A_i, B_i) at its midpoint, the Jacobians (Phi_i, Gamma_i) of RK4 on that
    // linear system, and ad <- Phi_i ad, bd <- Phi_i bd + Gamma_i. A substep stiff for one
    // linearization (the bound squares only until it decides both this and the caller's
    // question) sends the interval to the exact Jacobians.
    const int n = std::max(1, substeps);
    const double hs = h / n;
    const double limit = midpointStiffnessLimit(h, n);
    const double enough = stiffness ? std::min(limit, std::max(stiffness_enough, 0.0)) : limit;
    double rho = 0.0;
    bool stiff = false;
    const auto substep_model = [&](int i) {
      // the first substep's Jacobians go straight into ad, bd; later ones are chained onto them
      ocp::MatrixRef phi = i == 0 ? ad : ocp::MatrixRef(w.rk4.sub_a);
      ocp::MatrixRef gamma = i == 0 ? bd : ocp::MatrixRef(w.gamma_sub);
      double rho_i = rk4JacobiansOfLinearWithBound(w.a_c, w.b_c, hs, w, enough, phi, gamma);
      // not finite (A too large for its powers): as stiff, the exact Jacobians decide
      if (!(rho_i >= 0.0)) rho_i = std::numeric_limits<double>::infinity();
      rho = std::max(rho, rho_i);
      if (rho_i > limit) stiff = true;
      if (stiff || i == 0) return true;  // stiff: the exact Jacobians replace ad, bd
      w.rk4.acc_x.noalias() = w.rk4.sub_a * ad;
      ad = w.rk4.acc_x;
      w.rk4.acc_u.noalias() = w.rk4.sub_a * bd;
      bd = w.rk4.acc_u + w.gamma_sub;
      return true;
    };
    bool ok = true;
    if (x_mid && !x_next) {
      // up to the first stiff substep, as the integrating branch below (which only flows
      // after it): the same bound on one thread and two
      for (int i = 0; ok && !stiff && i < n; ++i)
        ok = f.linearize(data, rk4SubstepMidpointTime(t, h, n, i), x_mid[i], u, w.xdot, w.a_c,
                         w.b_c) &&
             model::allFinite(w.a_c) && model::allFinite(w.b_c) && substep_model(i);
    } else {
      ok = rk4IntegrateThroughMidpoints(
          f, data, t, x, u, h, n, w.rk4, x_next,
          [&](int i, double ts, const Eigen::VectorXd& xs, Eigen::VectorXd& k) {
            if (stiff) return f.flow(data, ts, xs, u, k);  // the rest is only for the end state
            return f.linearize(data, ts, xs, u, k, w.a_c, w.b_c) && model::allFinite(w.a_c) &&
                   model::allFinite(w.b_c) && substep_model(i);
          });
    }
    if (!ok) return false;
    if (stiffness) *stiffness = rho;
    if (!stiff) return model::allFinite(ad) && model::allFinite(bd);
    Eigen::VectorXd& end = x_next ? *x_next : w.xdot;
    return rk4IntegrateDerivatives(f, data, t, x, u, h, n, w.rk4, end, ad, bd);
  }
  if (exactRk4Jacobians(method, substeps)) {
    Eigen::VectorXd& end = x_next ? *x_next : w.xdot;
    if (!rk4IntegrateDerivatives(f, data, t, x, u, h, substeps, w.rk4, end, ad, bd)) return false;
    if (stiffness)
      *stiffness = spectralRadiusBound(w.rk4.a, w, stiffness_enough);  // the last stage's df/dx
    return true;
  }
  if (!f.linearize(data, t, x, u, w.xdot, w.a_c, w.b_c) ||
      !zohDiscretize(w.a_c, w.b_c, h, w.zoh, ad, bd))
    return false;
  if (stiffness) *stiffness = spectralRadiusBound(w.a_c, w, stiffness_enough);
  return !x_next || rk4Integrate(f, data, t, x, u, h, substeps, w.rk4, *x_next);
}

}  // namespace aimpc::solver
