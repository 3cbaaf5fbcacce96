#include "aimpc/solver/rk4.h"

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
      tmp_u(nx, nu) {}

bool rk4Step(const ocp::Dynamics& f, ocp::DynamicsData& data, double t, ocp::ConstVectorRef x,
             ocp::ConstVectorRef u, double h, Rk4Workspace& w, ocp::VectorRef x_next) {
  if (!f.flow(data, t, x, u, w.k1)) return false;
  w.xs = x + 0.5 * h * w.k1;
  if (!f.flow(data, t + 0.5 * h, w.xs, u, w.k2)) return false;
  w.xs = x + 0.5 * h * w.k2;
  if (!f.flow(data, t + 0.5 * h, w.xs, u, w.k3)) return false;
  w.xs = x + h * w.k3;
  if (!f.flow(data, t + h, w.xs, u, w.k4)) return false;
  x_next = x + (h / 6.0) * (w.k1 + 2.0 * w.k2 + 2.0 * w.k3 + w.k4);
  return x_next.allFinite();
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
  return x_next.allFinite() && ad.allFinite() && bd.allFinite();
}

}  // namespace aimpc::solver
