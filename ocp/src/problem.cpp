#include "aimpc/ocp/problem.h"

namespace aimpc::ocp {

ProblemData createProblemData(const OptimalControlProblem& p) {
  ProblemData d;
  d.dynamics = p.dynamics->createData();
  for (const auto& c : p.running)
    d.running.push_back(c->createData());
  for (const auto& c : p.terminal)
    d.terminal.push_back(c->createData());
  return d;
}

double runningCost(const OptimalControlProblem& p, ProblemData& d, const Reference& ref, double t,
                   ConstVectorRef x, ConstVectorRef u) {
  double v = 0.0;
  for (size_t i = 0; i < p.running.size(); ++i)
    if (p.running[i]->window.contains(t)) v += p.running[i]->value(*d.running[i], ref, t, x, u);
  return v;
}

void runningQuadratic(const OptimalControlProblem& p, ProblemData& d, const Reference& ref,
                      double t, ConstVectorRef x, ConstVectorRef u, double scale,
                      QuadraticApproximation& q) {
  q.setZero();
  for (size_t i = 0; i < p.running.size(); ++i)
    if (p.running[i]->window.contains(t))
      p.running[i]->addQuadratic(*d.running[i], ref, t, x, u, scale, q);
}

double terminalCost(const OptimalControlProblem& p, ProblemData& d, const Reference& ref, double t,
                    ConstVectorRef x) {
  double v = 0.0;
  const Vector no_input;  // terminal terms ignore u
  for (size_t i = 0; i < p.terminal.size(); ++i)
    if (p.terminal[i]->window.contains(t))
      v += p.terminal[i]->value(*d.terminal[i], ref, t, x, no_input);
  return v;
}

void terminalQuadratic(const OptimalControlProblem& p, ProblemData& d, const Reference& ref,
                       double t, ConstVectorRef x, QuadraticApproximation& q) {
  q.setZero();
  const Vector no_input;
  for (size_t i = 0; i < p.terminal.size(); ++i)
    if (p.terminal[i]->window.contains(t))
      p.terminal[i]->addQuadratic(*d.terminal[i], ref, t, x, no_input, 1.0, q);
}

}  // namespace aimpc::ocp
