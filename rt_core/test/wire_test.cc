#include "liftsim/rt_core/wire.h"

#include <gtest/gtest.h>

namespace liftsim {
namespace {

TEST(Wire, TensionOnlyWhenStretched) {
  const WireModel w{1e8, 1e6};
  EXPECT_EQ(WireTension(w, 9.99, 0.0, 10.0, 0.0), 0.0);
  EXPECT_EQ(WireTension(w, 10.0, -5.0, 10.0, 0.0), 0.0);
  EXPECT_NEAR(WireTension(w, 10.01, 0.0, 10.0, 0.0), 1e8 / 10.0 * 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(WireStiffness(w, 10.0), 1e7);
}

TEST(Wire, DampingActsOnStretchRateAndNeverPushes) {
  const WireModel w{1e8, 1e6};
  // Paying out at the rate the ends separate: no stretch rate, no damping force.
  EXPECT_NEAR(WireTension(w, 10.01, 0.5, 10.0, 0.5), 1e5, 1e-6);
  EXPECT_NEAR(WireTension(w, 10.01, 0.1, 10.0, 0.0), 1e5 + 1e6 / 10.0 * 0.1, 1e-6);
  // A fast-closing end cannot make the tension negative.
  EXPECT_EQ(WireTension(w, 10.001, -100.0, 10.0, 0.0), 0.0);
}

}  // namespace
}  // namespace liftsim
