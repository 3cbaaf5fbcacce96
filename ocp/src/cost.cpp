#include "aimpc/ocp/cost.h"

namespace aimpc::ocp {

void QuadraticApproximation::resize(int nx, int nu) {
  dx.setZero(nx);
  du.setZero(nu);
  dxx.setZero(nx, nx);
  duu.setZero(nu, nu);
  dux.setZero(nu, nx);
  value = 0.0;
}

void QuadraticApproximation::setZero() {
  value = 0.0;
  dx.setZero();
  du.setZero();
  dxx.setZero();
  duu.setZero();
  dux.setZero();
}

}  // namespace aimpc::ocp
