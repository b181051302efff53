#include "node/safe_decode.h"

#include <cstring>

namespace davil {

namespace {

// Walks an encoded message. Any step that would pass the end (or a length field that lies)
// sets ok = false, after which every step is a no-op.
class Cursor {
 public:
  Cursor(const uint8_t* data, int size, int64_t hash) : d_(data), size_(size) {
    int64_t h = 0;
    if (size < 8) ok_ = false;
    else
      for (int i = 0; i < 8; ++i) h = int64_t(uint64_t(h) << 8 | d_[i]);
    pos_ = 8;
    ok_ = ok_ && h == hash;
  }
  void bytes(int64_t n) {
    if (!ok_ || n < 0 || n > size_ - pos_) ok_ = false;
    else pos_ += int(n);
  }
  void i64(int n = 1) { bytes(8LL * n); }
  void f64(int n = 1) { bytes(8LL * n); }
  void i8(int n = 1) { bytes(n); }
  // A length field (int32, big-endian), returned for the arrays it sizes; -1 if it is not there.
  int32_t length() {
    if (!ok_ || size_ - pos_ < 4) {
      ok_ = false;
      return -1;
    }
    uint32_t v = uint32_t(d_[pos_]) << 24 | uint32_t(d_[pos_ + 1]) << 16 | uint32_t(d_[pos_ + 2]) << 8 | d_[pos_ + 3];
    pos_ += 4;
    int32_t n = int32_t(v);
    if (n < 0) ok_ = false;
    return ok_ ? n : -1;
  }
  void i32() { bytes(4); }
  // An LCM boolean: one byte, 0 or 1 (any other value would decode as true and re-encode as 1).
  void boolean() {
    if (ok_ && pos_ < size_ && d_[pos_] > 1) ok_ = false;
    bytes(1);
  }
  // An LCM string: int32 length counting the NUL, then the bytes, the last of them the NUL and
  // no other (lcm-gen would keep an inner NUL that its encoder then drops).
  void str() {
    int32_t n = length();
    if (!ok_ || n < 1 || n > size_ - pos_ || d_[pos_ + n - 1] != 0 || std::memchr(d_ + pos_, 0, size_t(n - 1)) != nullptr) {
      ok_ = false;
      return;
    }
    pos_ += n;
  }
  // n elements of elem_bytes each; n comes from a length field already read.
  void array(int32_t n, int elem_bytes) { bytes(n < 0 ? -1 : int64_t(n) * elem_bytes); }
  bool done() const { return ok_ && pos_ == size_; }

 private:
  const uint8_t* d_;
  int size_;
  int pos_ = 0;
  bool ok_ = true;
};

// plan_stage_t is fixed-size and nested without its own fingerprint.
const int kStageBytes = plan_stage_t()._getEncodedSizeNoHash();

// The fixed-size types: exactly their encoded size.
template <class T>
bool fixed_fits(const uint8_t* data, int size) {
  static const int bytes = T().getEncodedSize();
  Cursor c(data, size, T::getHash());
  c.bytes(bytes - 8);
  return c.done();
}

}  // namespace

bool wire_fits(const arm_state_t*, const uint8_t* data, int size) {
  Cursor c(data, size, arm_state_t::getHash());
  c.i64(4);  // utime run_id tick episode
  c.f64();   // sim_time
  int32_t n = c.length();
  c.array(n, 8 * 3);  // q qd tau
  c.f64(14 + 2 + 12);  // tool_pose finger_width wrench
  c.boolean();        // object_valid
  c.f64(7 + 6);       // object_pose object_twist
  c.i32();            // contact_count
  c.boolean();        // fallback
  c.i64(3);           // commands applied rejected clamped
  return c.done();
}

bool wire_fits(const controller_status_t*, const uint8_t* data, int size) {
  Cursor c(data, size, controller_status_t::getHash());
  c.i64(5);  // utime run_id tick state_tick episode
  c.i8(2);   // stage controller
  c.f64(14 + 14 + 12 + 7 + 7 + 1 + 12 + 72);  // x_ref x ee_error object_ref object object_error k d
  c.i8();    // qp_status
  c.i32();   // qp_iterations
  c.f64(2 + 4 + 2 + 1);  // qp_solve_us tick_us, errors and maxima, ee_tracking_error, max_object_error
  c.i64();   // infeasible_ticks
  c.boolean();  // dropped
  c.boolean();  // success
  c.i64();   // torque_digest
  return c.done();
}
bool wire_fits(const stiffness_t*, const uint8_t* data, int size) { return fixed_fits<stiffness_t>(data, size); }

bool wire_fits(const health_t*, const uint8_t* data, int size) {
  Cursor c(data, size, health_t::getHash());
  c.i64(2);  // utime run_id
  c.str();   // process
  c.i8();    // status
  c.str();   // message
  c.i64(6);  // tick late foreign undecodable handler_errors replayed
  c.f64(6);  // period and latency statistics
  return c.done();
}

bool wire_fits(const plan_t*, const uint8_t* data, int size) {
  Cursor c(data, size, plan_t::getHash());
  c.i64(4);  // utime run_id seq episode
  c.str();   // object
  c.f64();   // object_mass
  c.i32();   // grasp_pair
  c.f64(4 * 7 + 2);  // grasps, start tools, pregrasp_offset, grasp_width
  int32_t n = c.length();
  c.array(n, kStageBytes);
  return c.done();
}

bool wire_fits(const task_request_t*, const uint8_t* data, int size) {
  Cursor c(data, size, task_request_t::getHash());
  c.i64(3);  // utime run_id episode
  c.str();   // object
  c.f64(1 + 7 + 7);  // mass start_pose goal_pose
  c.i32();   // grasp_pair
  c.i64();   // seed
  c.f64();   // waypoint_z
  return c.done();
}

bool wire_fits(const torque_command_t*, const uint8_t* data, int size) {
  Cursor c(data, size, torque_command_t::getHash());
  c.i64(5);  // utime run_id seq episode state_tick
  int32_t n = c.length();
  c.array(n, 8);  // tau
  c.f64(4);       // finger_width finger_force
  return c.done();
}

}  // namespace davil
