// Conversions between Plan / Task and their LCM messages. Exact: every double is copied bit for
// bit both ways, so a plan that crossed LCM samples to the same references as the original.
#pragma once
#include <davil/plan_t.hpp>
#include <davil/task_request_t.hpp>

#include "trajectory/plan.h"

namespace davil {

plan_t to_msg(const Plan& plan);
// Throws std::invalid_argument for a malformed message (counts, NaN, non-unit quaternions).
Plan from_msg(const plan_t& msg);
task_request_t to_msg(const Task& task);
Task from_msg(const task_request_t& msg);

}  // namespace davil
