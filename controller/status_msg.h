// CONTROLLER_STATUS's episode figures: the one conversion of EpisodeMetrics to the message (the
// episode CSV's is episode_row, env/episode_csv.h). The episode tool reads them back from the
// last status, so both wirings report the same numbers by construction.
#pragma once
#include <davil/controller_status_t.hpp>

#include "controller/episode_metrics.h"

namespace davil {

// Writes the metrics' fields of st (errors, maxima, counts, success, the torque digest).
void write_metrics(const EpisodeMetrics& m, controller_status_t* st);

}  // namespace davil
