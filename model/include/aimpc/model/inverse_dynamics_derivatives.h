// Exact first derivatives of inverse dynamics tau = ID(q, v, a): dtau/dq, dtau/dv (nv x nv) in
// data.dtau_dq, data.dtau_dv, and dtau/da = M(q) in data.mass_matrix. Analytic world-frame
// recursion in the spirit of Carpentier and Mansard, "Analytical derivatives of rigid body
// dynamics algorithms", RSS 2018; derivation in model/README.md.
#pragma once

#include "aimpc/model/robot_data.h"

namespace aimpc::model {

void inverseDynamicsDerivatives(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef a);

}  // namespace aimpc::model
