// log2csv's reader (log/log_trace.h) on a log written here with LCM's own writer: the status
// and its command joined per state tick, labelled with the task, in log order; damaged events
// skipped and counted. The values must survive decoding: LCM's generated code reads doubles
// through int64_t pointers (lcm_coretypes.h), and under GCC's strict aliasing at -O2 the reader
// kept the zeros of its value-initialised message (K = 0 and object error 0 on every row) until
// everything including the message headers was built with -fno-strict-aliasing
// (lcmtypes/CMakeLists.txt). This test fails without that flag.
#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/task_request_t.hpp>
#include <davil/torque_command_t.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "node/bus.h"
#include "log/log_replay.h"
#include "log/log_summary.h"
#include "log/log_trace.h"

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

// A fresh file in the temp directory: mkstemp creates it with a unique name (it fills in the
// template's last six characters, which must be 'X'); the LCM writer then truncates it.
std::string temp_file(const char* stem) {
  std::string path = (std::filesystem::temp_directory_path() / stem).string() + "_" + std::string(6, 'X');
  const int fd = mkstemp(path.data());
  if (fd < 0) throw std::runtime_error("mkstemp failed for " + path);
  close(fd);
  return path;
}

TEST(LogTrace, JoinsStatusAndCommandPerStateTick) {
  const std::string path = temp_file("davil_log_trace");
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
  unlink(path.c_str());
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

// log_info's summary: counts, tick ranges and steps per channel, a reset (new episode) not
// counted as a step; undecodable events counted.
TEST(LogSummary, TicksAndStepsPerChannel) {
  const std::string path = temp_file("davil_log_summary");
  {
    lcm::LogFile log(path, "w");
    ASSERT_TRUE(log.good());
    auto state = [&](int64_t episode, int64_t tick) {
      arm_state_t st{};
      st.episode = episode;
      st.tick = tick;
      st.num_joints = 14;
      st.q.assign(14, 0.0);
      st.qd.assign(14, 0.0);
      st.tau.assign(14, 0.0);
      write(log, channel::kArmState, st, 1000 * tick);
    };
    state(0, 490);  // idle before the first task, then the reset to tick 0
    state(0, 500);
    for (int64_t tick = 0; tick < 40; ++tick) {
      torque_command_t c{};
      c.state_tick = tick;
      c.num_joints = 14;
      c.tau.assign(14, 0.0);
      write(log, channel::kTorqueCmd, c, 1000 * tick);
      if (tick % 10 == 0) state(1, tick);
    }
    lcm::LogEvent junk;
    junk.eventnum = 0;
    junk.timestamp = 50000;
    junk.channel = channel::kArmState;
    uint8_t bytes[3] = {1, 2, 3};
    junk.datalen = 3;
    junk.data = bytes;
    log.writeEvent(&junk);
  }
  const LogSummary s = summarise_log(path);
  unlink(path.c_str());
  EXPECT_EQ(s.events, 47);
  const ChannelSummary& a = s.channels.at(channel::kArmState);
  EXPECT_EQ(a.messages, 7);
  EXPECT_EQ(a.undecodable, 1);
  EXPECT_EQ(a.episodes, 2);
  EXPECT_EQ(a.first_tick, 490);
  EXPECT_EQ(a.last_tick, 30);
  EXPECT_EQ(a.min_step, 10);
  EXPECT_EQ(a.max_step, 10);
  EXPECT_EQ(a.last_us, 50000);
  const ChannelSummary& c = s.channels.at(channel::kTorqueCmd);
  EXPECT_EQ(c.messages, 40);
  EXPECT_EQ(c.min_step, 1);
  EXPECT_EQ(c.max_step, 1);
  EXPECT_EQ(c.last_tick, 39);
  const std::string text = to_text(s);
  EXPECT_NE(text.find("ticks 490..30 step 10..10 in 2 episodes"), std::string::npos) << text;
  EXPECT_THROW(summarise_log("/nonexistent/run.lcm"), std::runtime_error);
  // Bytes that are not a log are refused; an empty log is an empty summary.
  const std::string junk = temp_file("davil_not_a_log");
  std::FILE* f = std::fopen(junk.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("this is not an lcm-logger file", f);
  std::fclose(f);
  EXPECT_THROW(summarise_log(junk), std::runtime_error);
  EXPECT_THROW(trace_from_log(junk), std::runtime_error);
  EXPECT_THROW(stiffness_period(junk), std::runtime_error);
  std::fclose(std::fopen(junk.c_str(), "wb"));
  EXPECT_EQ(summarise_log(junk).events, 0);
  unlink(junk.c_str());
}

}  // namespace
}  // namespace davil
