// A handler's exception never crosses LCM's C dispatch: Subscriptions catches and counts it, and
// the bus keeps working. Without the guard, LCM 1.3.1 skips the free of the message being
// handled and the next handle() aborts in liblcm (lcm.c: "!lcm->in_handle", or the receive
// ring's in-order free) - the failure issue 17 reported.
#include <gtest/gtest.h>

#include <davil/stiffness_t.hpp>

#include <stdexcept>

#include "node/bus.h"

namespace davil {
namespace {

struct Thrower {
  int calls = 0, ok = 0;
  void on(const lcm::ReceiveBuffer*, const std::string&, const stiffness_t* m) {
    ++calls;
    if (m->seq % 3 == 0) throw std::runtime_error("every third message");
    if (m->seq % 7 == 0) throw 42;  // not even a std::exception
    ++ok;
  }
};

TEST(HandlerGuard, ExceptionsAreCaughtCountedAndTheBusGoesOn) {
  lcm::LCM bus("memq://");
  ASSERT_TRUE(bus.good());
  Thrower t;
  Subscriptions subs;
  subs.add(bus, channel::kStiffness, &t, &Thrower::on);
  int thrown = 0;
  for (int i = 1; i <= 300; ++i) {
    stiffness_t m{};
    m.seq = i;
    bus.publish(channel::kStiffness, &m);
    ASSERT_GT(bus.handleTimeout(100), 0) << "message " << i;
    thrown += (i % 3 == 0 || i % 7 == 0);
  }
  EXPECT_EQ(t.calls, 300);
  EXPECT_EQ(subs.handler_errors(), thrown);
  EXPECT_EQ(t.ok, 300 - thrown);
  EXPECT_NE(subs.last_handler_error().find("STIFFNESS"), std::string::npos) << subs.last_handler_error();
  // Bytes that do not decode are counted apart and never reach the handler.
  const uint8_t junk[12] = {1, 2, 3};
  bus.publish(channel::kStiffness, junk, sizeof junk);
  ASSERT_GT(bus.handleTimeout(100), 0);
  EXPECT_EQ(subs.undecodable(), 1);
  EXPECT_EQ(t.calls, 300);
}

TEST(HandlerGuard, DeliverTakesTheSamePath) {
  lcm::LCM bus("memq://");
  Thrower t;
  Subscriptions subs;
  subs.add(bus, channel::kStiffness, &t, &Thrower::on);
  stiffness_t m{};
  m.seq = 3;
  std::vector<uint8_t> b(size_t(m.getEncodedSize()));
  m.encode(b.data(), 0, int(b.size()));
  subs.deliver(channel::kStiffness, b.data(), int(b.size()));
  subs.deliver(channel::kStiffness, b.data(), int(b.size()) - 1);  // truncated
  subs.deliver("ELSEWHERE", b.data(), int(b.size()));              // nobody listens
  EXPECT_EQ(subs.handler_errors(), 1);
  EXPECT_EQ(subs.undecodable(), 1);
  EXPECT_EQ(t.calls, 1);
}

}  // namespace
}  // namespace davil
