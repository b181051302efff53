// safe_decode: every message type round-trips, and no byte sequence - truncated, appended, a
// lying length field, random mutations of a real message - throws, over-allocates or decodes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "node/safe_decode.h"

namespace davil {
namespace {

template <class T>
std::vector<uint8_t> encode(const T& m) {
  std::vector<uint8_t> b(size_t(m.getEncodedSize()));
  EXPECT_EQ(m.encode(b.data(), 0, int(b.size())), int(b.size()));
  return b;
}

arm_state_t a_state() {
  arm_state_t s{};
  s.utime = 123456789;
  s.run_id = 42;
  s.tick = 5000;
  s.episode = 3;
  s.num_joints = 14;
  s.q.assign(14, 0.25);
  s.qd.assign(14, -0.5);
  s.tau.assign(14, 3.0);
  s.object_valid = true;
  s.contact_count = 7;
  return s;
}

plan_t a_plan() {
  plan_t p{};
  p.run_id = 42;
  p.episode = 3;
  p.object = "stool";
  p.num_stages = 3;
  p.stages.resize(3);
  p.stages[1].stage = 1;
  return p;
}

health_t a_health() {
  health_t h{};
  h.process = "controller";
  h.message = "rejected 3 states";
  h.handler_errors = 2;
  return h;
}

task_request_t a_task() {
  task_request_t t{};
  t.object = "crate";
  t.mass = 5;
  return t;
}

torque_command_t a_command() {
  torque_command_t c{};
  c.episode = 3;
  c.state_tick = 17;
  c.num_joints = 14;
  c.tau.assign(14, 1.5);
  return c;
}

// Every prefix and every one-byte extension of a message is refused; the message itself decodes.
template <class T>
void check_exact(const T& m) {
  std::vector<uint8_t> b = encode(m);
  T out;
  ASSERT_TRUE(safe_decode(b.data(), int(b.size()), &out)) << T::getTypeName();
  EXPECT_EQ(encode(out), b) << T::getTypeName();
  for (size_t n = 0; n < b.size(); ++n) EXPECT_FALSE(safe_decode(b.data(), int(n), &out)) << T::getTypeName() << " cut to " << n;
  b.push_back(0);
  EXPECT_FALSE(safe_decode(b.data(), int(b.size()), &out)) << T::getTypeName() << " with a trailing byte";
}

TEST(SafeDecode, EveryTypeRoundTripsAndRefusesTruncatedOrAppendedBytes) {
  check_exact(a_state());
  check_exact(a_plan());
  check_exact(a_health());
  check_exact(a_task());
  check_exact(a_command());
  check_exact(controller_status_t{});
  check_exact(stiffness_t{});
}

// Writes a big-endian int32 where the generated code reads a length field.
void put_i32(std::vector<uint8_t>* b, size_t at, int32_t v) {
  for (int i = 0; i < 4; ++i) (*b)[at + size_t(i)] = uint8_t(uint32_t(v) >> (24 - 8 * i));
}

TEST(SafeDecode, LyingArrayLengthsAreRefusedBeforeAnythingIsAllocated) {
  // arm_state_t.num_joints sits after the hash, four int64 and sim_time: byte 48. These are the
  // values that make lcm-gen's resize throw std::length_error (negative) or allocate gigabytes.
  std::vector<uint8_t> b = encode(a_state());
  arm_state_t s;
  for (int32_t n : {-1, -14, 13, 15, 1 << 20, 0x7fffffff}) {
    std::vector<uint8_t> c = b;
    put_i32(&c, 48, n);
    EXPECT_FALSE(safe_decode(c.data(), int(c.size()), &s)) << "num_joints " << n;
  }
  // torque_command_t.num_joints: after the hash and five int64, byte 48.
  b = encode(a_command());
  torque_command_t cmd;
  for (int32_t n : {-1, 0, 13, 1 << 28}) {
    std::vector<uint8_t> c = b;
    put_i32(&c, 48, n);
    EXPECT_FALSE(safe_decode(c.data(), int(c.size()), &cmd)) << "num_joints " << n;
  }
  // plan_t: the object string's length at byte 40, then num_stages at the end's fixed offset.
  b = encode(a_plan());
  plan_t p;
  for (int32_t n : {-5, 0, 1, 7, 1 << 30}) {  // "stool\0" is 6: 0 and negative lengths read out of bounds in lcm-gen
    std::vector<uint8_t> c = b;
    put_i32(&c, 40, n);
    EXPECT_FALSE(safe_decode(c.data(), int(c.size()), &p)) << "object length " << n;
  }
  const size_t stages_at = b.size() - 3 * size_t(plan_stage_t()._getEncodedSizeNoHash()) - 4;
  for (int32_t n : {-1, 2, 4, 1 << 24}) {
    std::vector<uint8_t> c = b;
    put_i32(&c, stages_at, n);
    EXPECT_FALSE(safe_decode(c.data(), int(c.size()), &p)) << "num_stages " << n;
  }
  // And a string that does not end in its NUL.
  std::vector<uint8_t> c = b;
  c[40 + 4 + 5] = 'x';
  EXPECT_FALSE(safe_decode(c.data(), int(c.size()), &p));
}

// Random flips, truncations and appends of real messages never throw and every accepted one
// re-encodes to exactly its bytes.
template <class T>
void mutate_many(const T& m, std::mt19937& rng, int* accepted) {
  const std::vector<uint8_t> b = encode(m);
  for (int i = 0; i < 4000; ++i) {
    std::vector<uint8_t> c = b;
    const int flips = 1 + int(rng() % 4);
    for (int f = 0; f < flips; ++f) c[8 + rng() % (c.size() - 8)] ^= uint8_t(1u << (rng() % 8));
    if (rng() % 4 == 0) c.resize(rng() % c.size());
    if (rng() % 8 == 0) c.insert(c.end(), rng() % 16, uint8_t(rng()));
    T out;
    bool ok = false;
    EXPECT_NO_THROW(ok = safe_decode(c.data(), int(c.size()), &out));
    if (ok) {
      ++*accepted;
      EXPECT_EQ(encode(out), c);
    }
  }
}

TEST(SafeDecode, MutatedRealMessagesNeverThrowAndWhatDecodesIsExact) {
  std::mt19937 rng(7);
  int accepted = 0;
  mutate_many(a_state(), rng, &accepted);
  mutate_many(a_plan(), rng, &accepted);
  mutate_many(a_health(), rng, &accepted);
  mutate_many(a_task(), rng, &accepted);
  mutate_many(a_command(), rng, &accepted);
  mutate_many(stiffness_t{}, rng, &accepted);
  mutate_many(controller_status_t{}, rng, &accepted);
  EXPECT_GT(accepted, 1000);  // flips of plain values still decode: they are well-formed
}

TEST(SafeDecode, AnotherTypeOrNoBytesAreRefused) {
  std::vector<uint8_t> b = encode(a_command());
  arm_state_t s;
  EXPECT_FALSE(safe_decode(b.data(), int(b.size()), &s));
  EXPECT_FALSE(safe_decode(nullptr, 0, &s));
  EXPECT_FALSE(safe_decode(b.data(), -1, &s));
}

}  // namespace
}  // namespace davil
