#include "liftsim/rt_core/radiation/convolution.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic_radiation.h"

namespace liftsim {
namespace {

TEST(Convolution, ConstantKernelIntegratesTheVelocity) {
  // K = 2 on [0, 1 s]: mu(t) = 2 int_0^t nu for t <= 1 (trapezoid exact for linear nu).
  const double dt = 0.01;
  ConvolutionRadiation conv({{0, 0, std::vector<double>(101, 2.0)}}, dt);
  EXPECT_EQ(conv.Memory(), Vec6::Zero());
  for (int n = 0; n <= 100; ++n) {
    Vec6 nu = Vec6::Zero();
    nu(0) = n * dt;  // nu = t
    conv.Push(nu);
    const double t = n * dt;
    EXPECT_NEAR(conv.Memory()(0), 2.0 * 0.5 * t * t, 1e-12) << n;
  }
  // Past the memory: mu(t) = 2 int_{t-1}^t s ds = 2 (t - 1/2).
  for (int n = 101; n <= 300; ++n) {
    Vec6 nu = Vec6::Zero();
    nu(0) = n * dt;
    conv.Push(nu);
  }
  EXPECT_NEAR(conv.Memory()(0), 2.0 * (3.0 - 0.5), 1e-10);
  EXPECT_EQ(conv.Force()(0), -conv.Memory()(0));
  conv.Reset();
  EXPECT_EQ(conv.Memory(), Vec6::Zero());
}

TEST(Convolution, StepResponseOfTheAnalyticKernel) {
  const testing::AnalyticKernel heave = testing::HeaveKernel();
  const double dt = 0.01;
  std::vector<double> k;
  for (int m = 0; m * dt <= 40.0; ++m)
    k.push_back(heave.Impulse(m * dt));
  ConvolutionRadiation conv({{2, 2, k}}, dt);
  Vec6 nu = Vec6::Zero();
  nu(2) = 1.0;
  double max_err = 0.0;
  for (int n = 0; n < 3000; ++n) {
    conv.Push(nu);
    max_err = std::max(max_err, std::abs(conv.Memory()(2) - heave.Step(n * dt)));
  }
  EXPECT_LT(max_err, 1e-4 * heave.terms[0].b);
}

TEST(Convolution, KernelsFromTheDatabase) {
  const HydroDatabase db = testing::AnalyticDatabase(testing::Grid(0.02, 8.0, 0.02), true);
  RetardationOptions o;
  o.tail.exponent = 2.0;
  o.tail.end_factor = 200.0;
  const auto kernels = RetardationKernels(db, 0.05, 30.0, o);
  // 22, 24, 42, 33, 44, 66 (the yaw damping is tiny but not zero).
  ASSERT_EQ(kernels.size(), 6u);
  for (const RetardationKernel& k : kernels)
    EXPECT_EQ(k.k.size(), 601u);
  const testing::AnalyticKernel heave = testing::HeaveKernel();
  for (const RetardationKernel& k : kernels) {
    if (k.row != 2) continue;
    for (int m = 0; m < 600; m += 37) {
      EXPECT_NEAR(k.k[m], heave.Impulse(m * 0.05), 2e-3 * heave.Impulse(0.0)) << m;
    }
  }
}

}  // namespace
}  // namespace liftsim
