#include "aimpc/solver/rk4.h"

#include <algorithm>
#include <cmath>

#include "aimpc/model/all_finite.h"

namespace aimpc::solver {

Rk4Workspace::Rk4Workspace(int nx, int nu)
    : k1(nx),
      k2(nx),
      k3(nx),
      k4(nx),
      xs(nx),
      a(nx, nx),
      b(nx, nu),
      dkx(nx, nx),
      dku(nx, nu),
      dkx_prev(nx, nx),
      dku_prev(nx, nu),
      tmp_x(nx, nx),
      tmp_u(nx, nu),
      x_sub(nx),
      sub_a(nx, nx),
      sub_b(nx, nu),
      acc_x(nx, nx),
      acc_u(nx, nu) {}

int rk4Substeps(double h, double max_step) {
  if (!(max_step > 0.0) || !(h > max_step)) return 1;
  // 1e-9 relative slack: h an exact multiple of max_step must not get one substep more.
  return static_cast<int>(std::ceil(h / max_step * (1.0 - 1e-9)));
}

bool rk4Step(const ocp::Dynamics& f, ocp::DynamicsData& data, double t, ocp::ConstVectorRef x,
             ocp::ConstVectorRef u, double h, Rk4Workspace& w, ocp::VectorRef x_next) {
  return rk4Integrate(f, data, t, x, u, h, 1, w, x_next);
}

bool rk4StepDerivatives(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                        ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h, Rk4Workspace& w,
                        ocp::VectorRef x_next, ocp::MatrixRef ad, ocp::MatrixRef bd) {
  // Stage 1: dk/dx = A1, dk/du = B1.
  if (!f.linearize(data, t, x, u, w.k1, w.dkx, w.dku)) return false;
  ad = (h / 6.0) * w.dkx;
  bd = (h / 6.0) * w.dku;
  const double c[3] = {0.5 * h, 0.5 * h, h};
  const double tt[3] = {t + 0.5 * h, t + 0.5 * h, t + h};
  const double weight[3] = {h / 3.0, h / 3.0, h / 6.0};
  Eigen::VectorXd* k_prev = &w.k1;
  Eigen::VectorXd* k_out[3] = {&w.k2, &w.k3, &w.k4};
  for (int s = 0; s < 3; ++s) {
    w.xs = x + c[s] * (*k_prev);
    if (!f.linearize(data, tt[s], w.xs, u, *k_out[s], w.a, w.b)) return false;
    // dk/dx = A (I + c dk_prev/dx), dk/du = A c dk_prev/du + B
    w.dkx.swap(w.dkx_prev);
    w.dku.swap(w.dku_prev);
    w.dkx = w.a;
    w.dkx.noalias() += c[s] * w.a * w.dkx_prev;
    w.dku = w.b;
    w.dku.noalias() += c[s] * w.a * w.dku_prev;
    ad += weight[s] * w.dkx;
    bd += weight[s] * w.dku;
    k_prev = k_out[s];
  }
  ad.diagonal().array() += 1.0;
  x_next = x + (h / 6.0) * (w.k1 + 2.0 * w.k2 + 2.0 * w.k3 + w.k4);
  return model::allFinite(x_next) && model::allFinite(ad) && model::allFinite(bd);
}

bool rk4Integrate(const ocp::Dynamics& f, ocp::DynamicsData& data, double t, ocp::ConstVectorRef x,
                  ocp::ConstVectorRef u, double h, int substeps, Rk4Workspace& w,
                  ocp::VectorRef x_next) {
  return rk4IntegrateThroughMidpoints(
      f, data, t, x, u, h, substeps, w, &x_next,
      [&](int, double ts, const Eigen::VectorXd& xs, Eigen::VectorXd& k) {
        return f.flow(data, ts, xs, u, k);
      });
}

bool rk4IntegrateRecordingMidpoints(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                                    ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                                    int substeps, Rk4Workspace& w, Eigen::VectorXd& x_next,
                                    Eigen::VectorXd* x_mid) {
  return rk4IntegrateThroughMidpoints(
      f, data, t, x, u, h, substeps, w, &x_next,
      [&](int i, double ts, const Eigen::VectorXd& xs, Eigen::VectorXd& k) {
        x_mid[i] = xs;
        return f.flow(data, ts, xs, u, k);
      });
}

bool rk4IntegrateDerivatives(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                             ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h, int substeps,
                             Rk4Workspace& w, ocp::VectorRef x_next, ocp::MatrixRef ad,
                             ocp::MatrixRef bd) {
  if (substeps <= 1) return rk4StepDerivatives(f, data, t, x, u, h, w, x_next, ad, bd);
  const double hs = h / substeps;
  if (!rk4StepDerivatives(f, data, t, x, u, hs, w, x_next, ad, bd)) return false;
  for (int i = 1; i < substeps; ++i) {
    w.x_sub = x_next;
    if (!rk4StepDerivatives(f, data, t + i * hs, w.x_sub, u, hs, w, x_next, w.sub_a, w.sub_b))
      return false;
    w.acc_x.noalias() = w.sub_a * ad;
    ad = w.acc_x;
    w.acc_u.noalias() = w.sub_a * bd;
    bd = w.acc_u + w.sub_b;
  }
  return model::allFinite(ad) && model::allFinite(bd);
}

}  // namespace aimpc::solver
