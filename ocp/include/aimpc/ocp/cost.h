// Cost terms of the optimal control problem (paper eq. 1 and the soft constraints of eq. 4).
// A running term contributes its value L(t, x, u) integrated over time; a terminal term
// contributes Phi(x(T)) (its u arguments are ignored). Each term supplies its value, gradient
// and Gauss-Newton Hessian; least-squares terms also expose their residual r with
// L = r^T r, so that the contract test can check H = 2 J_r^T J_r against finite differences.
// Switching (the paper's "switching between subsystems"): a term is active for absolute times
// t in [active_from, active_until); outside it contributes nothing.
#pragma once

#include <limits>
#include <memory>
#include <string>

#include "aimpc/ocp/reference.h"
#include "aimpc/ocp/types.h"

namespace aimpc::ocp {

// Second-order expansion L + Lx dx + Lu du + 1/2 [dx; du]^T [Lxx Lux^T; Lux Luu] [dx; du].
struct QuadraticApproximation {
  QuadraticApproximation() = default;
  QuadraticApproximation(int nx, int nu) { resize(nx, nu); }
  void resize(int nx, int nu);
  void setZero();
  double value = 0.0;
  Vector dx, du;
  Matrix dxx, duu, dux;  // dux: nu x nx
};

struct ActivationWindow {
  double active_from = -std::numeric_limits<double>::infinity();
  double active_until = std::numeric_limits<double>::infinity();
  bool contains(double t) const { return t >= active_from && t < active_until; }
};

struct CostData {
  virtual ~CostData() = default;
};

class CostTerm {
 public:
  explicit CostTerm(std::string name) : name_(std::move(name)) {}
  virtual ~CostTerm() = default;
  const std::string& name() const { return name_; }

  virtual std::unique_ptr<CostData> createData() const { return std::make_unique<CostData>(); }
  virtual double value(CostData& data, const Reference& ref, double t, ConstVectorRef x,
                       ConstVectorRef u) const = 0;
  // Adds scale * (value, gradient, Gauss-Newton Hessian) into q.
  virtual void addQuadratic(CostData& data, const Reference& ref, double t, ConstVectorRef x,
                            ConstVectorRef u, double scale, QuadraticApproximation& q) const = 0;
  // Least-squares residual (L = r^T r); size 0 for terms that are not least squares.
  virtual int residualSize() const { return 0; }
  virtual void residual(CostData&, const Reference&, double, ConstVectorRef, ConstVectorRef,
                        VectorRef) const {}

  ActivationWindow window;

 private:
  std::string name_;
};

}  // namespace aimpc::ocp
