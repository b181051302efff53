// Our decode entry point for every message type. lcm-gen's decode trusts the length fields it
// reads: a negative or huge array length makes its resize throw std::length_error or allocate
// gigabytes, and a string length of 0 or below makes std::string::assign read out of bounds.
// safe_decode walks the encoded layout first, checks every length field against the bytes that
// are actually there (and that nothing trails the message), and only then lets the generated
// decode run. So no byte sequence can throw, over-allocate or read past the buffer.
#pragma once
#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/health_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/task_request_t.hpp>
#include <davil/torque_command_t.hpp>

#include <cstdint>

namespace davil {

// True when data[0, size) is exactly one encoded message of its type (fingerprint included):
// every length field fits the bytes present, strings end in their NUL, no bytes trail.
bool wire_fits(const arm_state_t*, const uint8_t* data, int size);
bool wire_fits(const controller_status_t*, const uint8_t* data, int size);
bool wire_fits(const health_t*, const uint8_t* data, int size);
bool wire_fits(const plan_t*, const uint8_t* data, int size);
bool wire_fits(const stiffness_t*, const uint8_t* data, int size);
bool wire_fits(const task_request_t*, const uint8_t* data, int size);
bool wire_fits(const torque_command_t*, const uint8_t* data, int size);

// Decodes into *out only a message that wire_fits; false (and *out unspecified) otherwise.
// Never throws.
template <class T>
bool safe_decode(const void* data, int size, T* out) noexcept {
  if (data == nullptr || size < 8 || !wire_fits(static_cast<const T*>(nullptr), static_cast<const uint8_t*>(data), size))
    return false;
  try {
    return out->decode(data, 0, size) == size;
  } catch (...) {  // cannot happen after wire_fits; kept so that nothing ever leaves this call
    return false;
  }
}

}  // namespace davil
