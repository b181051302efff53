// log2csv's reader (tools/log_trace.h) on a log written here with LCM's own writer: the status
// and its command joined per state tick, labelled with the task, in log order; damaged events
// skipped and counted. The values must survive decoding: LCM's generated code reads doubles
// through int64_t pointers (lcm_coretypes.h), and under GCC's strict aliasing at -O2 the reader
// kept the zeros of its value-initialised message (K = 0 and object error 0 on every row) until
// everything including the message headers was built with -fno-strict-aliasing
// (lcmtypes/CMakeLists.txt). This test fails without that flag.
#include <davil/controller_status_t.hpp>
#include <davil/task_request_t.hpp>
#include <davil/torque_command_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <vector>

#include "node/bus.h"
#include "tools/log_trace.h"

namespace davil {
namespace {

template <class M>
void write(lcm::LogFile& log, const char* channel, const M& m, int64_t t) {
  std::vector<uint8_t> buf(size_t(m.getEncodedSize()));
  m.encode(buf.data(), 0, int(buf.size()));
  lcm::LogEvent ev;
  ev.eventnum = 0;
  ev.timestamp = t;
  ev.channel = channel;
  ev.datalen = int32_t(buf.size());
  ev.data = buf.data();
  ASSERT_EQ(log.writeEvent(&ev), 0);
}

TEST(LogTrace, JoinsStatusAndCommandPerStateTick) {
  char path[] = "/tmp/davil_log_trace_XXXXXX";  // mkstemp fills in the Xs
  int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  close(fd);
  {
    lcm::LogFile log(path, "w");
    ASSERT_TRUE(log.good());
    task_request_t task{};
    task.episode = 7;
    task.object = "stool";
    task.mass = 2.5;
    task.seed = 42;
    write(log, channel::kTaskRequest, task, 1);
    for (int64_t tick = 0; tick < 5; ++tick) {
      torque_command_t c{};
      c.state_tick = tick;
      c.num_joints = 14;
      c.tau.assign(14, 0.0);
      c.tau[3] = 20.0 + double(tick);
      write(log, channel::kTorqueCmd, c, 10 + tick);
      controller_status_t s{};
      s.episode = 7;
      s.state_tick = tick;
      s.stage = tick < 3 ? 0 : 1;
      for (int i = 0; i < 6; ++i) s.k[0][i] = i < 3 ? 1500 + 20 * double(tick) : 150;
      s.object_error = 0.001 * double(tick);
      write(log, channel::kControllerStatus, s, 11 + tick);
    }
    lcm::LogEvent junk;
    junk.eventnum = 0;
    junk.timestamp = 99;
    junk.channel = channel::kControllerStatus;
    uint8_t bytes[5] = {1, 2, 3, 4, 5};
    junk.datalen = 5;
    junk.data = bytes;
    log.writeEvent(&junk);
  }
  const LogTrace t = trace_from_log(path);
  unlink(path);
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.undecodable, 1);
  for (int64_t tick = 0; tick < 5; ++tick) {
    const TraceRow& r = t.rows[size_t(tick)];
    EXPECT_EQ(r.object, "stool");
    EXPECT_EQ(r.mass, 2.5);
    EXPECT_EQ(r.seed, 42);
    EXPECT_EQ(r.tick, tick);
    EXPECT_EQ(r.stage, tick < 3 ? 0 : 1);
    EXPECT_EQ(r.k[0], 1500 + 20 * double(tick));
    EXPECT_EQ(r.k[5], 150);
    EXPECT_EQ(r.tau[3], 20.0 + double(tick));
    EXPECT_EQ(r.object_error, 0.001 * double(tick));
  }
  EXPECT_THROW(trace_from_log("/nonexistent/run.lcm"), std::runtime_error);
}

}  // namespace
}  // namespace davil
