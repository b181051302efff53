#include "view/bus_view.h"

#include <cmath>
#include <cstdio>

#include "node/arm_state_msg.h"
#include "trajectory/plan_msg.h"

namespace davil {

void BusView::on_task(const task_request_t& m) {
  if (!ours(m.run_id) || m.episode < episode_) return;
  if (m.episode > episode_) path_.clear(), status_.reset();
  episode_ = m.episode;
  object_ = m.object;
  mass_ = m.mass;
}

void BusView::on_state(const arm_state_t& m) {
  if (!usable(m) || !ours(m.run_id)) return;
  // Newest wins: an older tick of this episode (a late or replayed copy) is not drawn.
  if (state_ && m.episode == state_->episode && m.tick <= state_->tick) return;
  if (state_ && m.episode < state_->episode) return;
  state_ = m;
  ++states_;
}

void BusView::on_plan(const plan_t& m) {
  if (!ours(m.run_id) || m.episode < episode_) return;
  try {
    const Plan plan = from_msg(m);
    path_.clear();
    PlanSample s;
    for (double t = 0; t <= plan.duration(); t += 0.1) {
      plan.sample(t, &s);
      path_.push_back(s.object.pose.p);
    }
    episode_ = m.episode;
    if (object_.empty()) object_ = plan.object, mass_ = plan.mass;
  } catch (const std::exception&) {
    // A plan the controller would reject is not drawn either.
  }
}

void BusView::on_status(const controller_status_t& m) {
  if (!ours(m.run_id)) return;
  if (status_ && (m.episode < status_->episode || (m.episode == status_->episode && m.tick <= status_->tick))) return;
  status_ = m;
}

void BusView::apply(Scene& s) const {
  if (!state_) return;
  StartState st;
  for (int i = 0; i < 14; ++i) st.q[i] = state_->q[size_t(i)];  // usable(): 14 joints
  st.finger_width = {state_->finger_width[0], state_->finger_width[1]};
  for (int k = 0; k < 7; ++k) st.object_pose[k] = state_->object_pose[k];
  s.reset(st);
}

std::string BusView::top_text() const {
  static const char* stages[] = {"grasp", "pick", "place", "settle", "done"};
  char b[200];
  const int stage = status_ ? status_->stage : -1;
  std::snprintf(b, sizeof b, "%s %.1f kg  episode %lld  t = %.2f s  %s", object_.empty() ? "?" : object_.c_str(), mass_,
                state_ ? (long long)state_->episode : -1LL, state_ ? double(state_->tick) * 0.001 : 0.0,
                stage >= 0 && stage <= 4 ? stages[stage] : "no plan");
  return b;
}

std::string BusView::bottom_text() const {
  if (!status_) return "K: no CONTROLLER_STATUS";
  char b[300];
  std::snprintf(b, sizeof b, "K left  %.0f %.0f %.0f N/m  %.0f %.0f %.0f Nm/rad\nK right %.0f %.0f %.0f N/m  %.0f %.0f %.0f Nm/rad\n"
                "tracking error so far %.4f m",
                status_->k[0][0], status_->k[0][1], status_->k[0][2], status_->k[0][3], status_->k[0][4], status_->k[0][5],
                status_->k[1][0], status_->k[1][1], status_->k[1][2], status_->k[1][3], status_->k[1][4], status_->k[1][5],
                status_->tracking_error);
  return b;
}

}  // namespace davil
