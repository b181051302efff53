// The TTL a bus URL asks for: what decides whether a process warns that its traffic can leave
// this host.
#include <gtest/gtest.h>

#include "node/bus.h"

namespace davil {
namespace {

TEST(BusTtl, ReadsTheTtlOption) {
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667?ttl=0"), 0);
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667"), 0);  // LCM's default is 0
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667?ttl=1"), 1);
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667?ttl=05"), 5);  // not 0, however it is spelled
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667?recv_buf_size=2097152&ttl=32"), 32);
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=2097152"), 0);
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667?ttl=x"), -1);
  EXPECT_EQ(bus_ttl("udpm://239.255.76.67:7667?ttl="), -1);
  EXPECT_EQ(bus_ttl("memq://"), 0);  // never leaves the process
}

}  // namespace
}  // namespace davil
