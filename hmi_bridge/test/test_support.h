#pragma once
// Shared by hmi_bridge's tests: a DDS domain of their own on the loopback configuration, process-
// unique entity ids (several test processes may share a domain id), a model and snapshots.

#include <cstdint>
#include <string>
#include <string_view>

#include "liftsim/hmi_bridge/dds_config.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/model.h"

namespace liftsim::hmi_bridge::test_support {

// 0..230, fixed for the process: LIFTSIM_TEST_DDS_DOMAIN if set, else random mixed with the pid.
std::uint32_t TestDomainId();
// TestDomainId() with the default (loopback) configuration.
DdsDomainConfig TestDomain();

// "<base>-<pid>": ids no other test process uses.
std::string UniqueId(std::string_view base);
// A sim_id no other test process uses (derived from the pid).
std::uint32_t UniqueSimId();

// One vessel, two cranes, one payload, with UniqueId() ids; dt 1 ms.
Model TestModel();
// Outputs for `step` of TestModel(): every field a different value, derived from step.
Snapshot TestSnapshot(std::int64_t step);

// A file of the source tree (hmi_bridge/<relative>) and file helpers.
std::string SourcePath(std::string_view relative);
std::string ReadFile(const std::string& path);
void WriteFile(const std::string& path, std::string_view text);
// A path in the temporary directory unique to this process.
std::string TempPath(std::string_view name);

}  // namespace liftsim::hmi_bridge::test_support
