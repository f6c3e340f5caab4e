#include "summary_json.h"

#include <gtest/gtest.h>

namespace liftsim::app {
namespace {

TEST(SummaryJson, HoldsRunFactsAndPerCraneDaf) {
  Model m;
  m.dt_s = 0.001;
  CraneModel c;
  c.id = "main";
  m.cranes.push_back(c);
  ExecutiveReport r;
  r.steps = 1000;
  r.simulated_time_s = 1.0;
  r.wall_time_s = 0.5;
  r.overruns = 3;
  r.step_cost.median_ns = 1234.0;
  Outputs last;
  last.cranes[0].max_tension_N = 600e3;
  last.cranes[0].static_load_N = 500e3;
  last.cranes[0].daf = 1.2;
  SummaryExtras e;
  e.scenario_name = "s";
  e.mode = RunMode::kFast;
  const nlohmann::json j = MakeSummaryJson(m, r, last, e);
  EXPECT_EQ(j["steps"], 1000);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 2.0);
  EXPECT_EQ(j["overruns"], 3);
  EXPECT_EQ(j["mode"], "fast");
  EXPECT_DOUBLE_EQ(j["step_cost_ns"]["median"].get<double>(), 1234.0);
  EXPECT_FALSE(j.contains("wakeup_latency_ns"));  // fast mode does not sleep
  ASSERT_EQ(j["cranes"].size(), 1u);
  EXPECT_EQ(j["cranes"][0]["id"], "main");
  EXPECT_DOUBLE_EQ(j["cranes"][0]["daf"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(j["cranes"][0]["static_load_N"].get<double>(), 500e3);
}

}  // namespace
}  // namespace liftsim::app
