#include "aimpc/sim/planning_actuation.h"

#include "aimpc/model/actuation.h"

namespace aimpc::sim {
namespace {
PlanningActuation* g_active = nullptr;
void controlCallback(const mjModel* m, mjData* d) {
  if (g_active) g_active->apply(m, d);
}
}  // namespace

PlanningActuation::PlanningActuation(const model::RobotModel& model)
    : model_(model), data_(model), wheel_u_(Eigen::VectorXd::Zero(model.nu())) {}

void PlanningActuation::apply(const mjModel* m, mjData* d) {
  for (int k = 0; k < model_.nu(); ++k)
    wheel_u_[k] = model_.input(k).kind == model::InputKind::kWheel ? d->ctrl[k] : 0.0;
  const Eigen::Map<const Eigen::VectorXd> q(d->qpos, m->nq);
  model::actuationForce(model_, data_, q, wheel_u_, false);
  Eigen::Map<Eigen::VectorXd>(d->qfrc_applied, m->nv) = data_.actuation_force;
}

ScopedControlCallback::ScopedControlCallback(PlanningActuation& actuation)
    : previous_(mjcb_control) {
  g_active = &actuation;
  mjcb_control = controlCallback;
}

ScopedControlCallback::~ScopedControlCallback() {
  mjcb_control = previous_;
  g_active = nullptr;
}

}  // namespace aimpc::sim
