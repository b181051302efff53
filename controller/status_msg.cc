#include "controller/status_msg.h"

namespace davil {

void write_metrics(const EpisodeMetrics& m, controller_status_t* st) {
  for (int a = 0; a < 2; ++a) st->ee_tracking_error[a] = m.ee_error(a);
  st->tracking_error = m.tracking_error();
  st->carry_error = m.carry_error();
  st->max_abs_torque = m.max_abs_torque();
  st->max_internal_force = m.max_internal_force();
  st->max_object_error = m.max_object_error();
  st->infeasible_ticks = m.infeasible_ticks();
  st->dropped = m.dropped();
  st->success = m.success();
  st->torque_digest = int64_t(m.torque_digest());
}

}  // namespace davil
