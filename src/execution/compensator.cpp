#include "execution/compensator.h"

namespace cogil {

JointVector isac_encoder_offset_deg(Arm arm) {
  JointVector q = JointVector::Zero();
  if (arm == Arm::right)
    q.head<6>() << 2.2, -1.5, 2.6, 1.0, -1.8, 0.8;
  else
    q.head<6>() << -1.6, 2.0, 2.4, -1.2, 2.2, -0.7;
  return q;
}

ExecutionOptions with_isac_body_error(ExecutionOptions options) {
  for (Arm arm : kArms) options.encoder_offset_deg(arm) = isac_encoder_offset_deg(arm);
  return options;
}

}  // namespace cogil
