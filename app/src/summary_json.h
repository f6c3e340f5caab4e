#pragma once
// The run summary written by `liftsim run --summary-json FILE` (docs/outputs.md).

#include <nlohmann/json.hpp>
#include <string>

#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/model.h"

namespace liftsim::app {

struct SummaryExtras {
  std::string scenario_name;
  std::string build_id;
  RunMode mode = RunMode::kRealtime;
  nlohmann::json can;     // counters per CAN source (may be null)
  nlohmann::json record;  // recording facts (may be null)
  nlohmann::json dds;     // DDS facts (may be null)
};

nlohmann::json LatencyJson(const LatencyStats& s);

// `last` is the final snapshot (its crane outputs carry the maximum tension of the run).
nlohmann::json MakeSummaryJson(const Model& model, const ExecutiveReport& report,
                               const Outputs& last, const SummaryExtras& extras);

}  // namespace liftsim::app
