// InjectedFaults: the sim-time windows in which a simulated sensor plays a requested fault (issue 21 item 1).
#include "rossini_sim/injected_faults.h"

#include <gtest/gtest.h>

#include <cmath>

using rossini_sim::InjectedFaults;

TEST(InjectedFaults, AFaultIsActiveInItsWindowOnly) {
  InjectedFaults f;
  EXPECT_FALSE(f.active(0, 1.0));
  f.inject(0, 10.0, 0.5);
  EXPECT_FALSE(f.active(0, 9.99));
  EXPECT_TRUE(f.active(0, 10.0));
  EXPECT_TRUE(f.active(0, 10.49));
  EXPECT_FALSE(f.active(0, 10.5));
  EXPECT_FALSE(f.active(1, 10.2)) << "another kind is not active";
}

TEST(InjectedFaults, ALaterFaultOfTheSameKindReplacesTheEarlierAndABadDurationClearsIt) {
  InjectedFaults f;
  f.inject(2, 10.0, 5.0);
  f.inject(2, 20.0, 1.0);
  EXPECT_FALSE(f.active(2, 12.0));
  EXPECT_TRUE(f.active(2, 20.5));
  f.inject(2, 20.0, 0.0);
  EXPECT_FALSE(f.active(2, 20.5));
  f.inject(2, 20.0, 1.0);
  f.inject(2, 20.0, std::nan(""));
  EXPECT_FALSE(f.active(2, 20.5)) << "a NaN duration clears the fault rather than making it endless";
  f.inject(2, 20.0, INFINITY);
  EXPECT_FALSE(f.active(2, 20.5));
}
