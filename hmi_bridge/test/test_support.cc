#include "test_support.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace liftsim::hmi_bridge::test_support {

namespace {

// Belt and braces: should anything create a Cyclone domain implicitly (hmi_bridge never does),
// it would read CYCLONEDDS_URI, so point it at the loopback configuration too.
const bool kLoopbackUriSet = [] {
  const std::string uri = "file://" + SourcePath("config/cyclonedds-loopback.xml");
  // Static initialisation, before any thread exists.
  return setenv("CYCLONEDDS_URI", uri.c_str(), 1) == 0;  // NOLINT(concurrency-mt-unsafe)
}();

}  // namespace

std::uint32_t TestDomainId() {
  static const std::uint32_t id = [] {
    if (const char* env =
            std::getenv("LIFTSIM_TEST_DDS_DOMAIN")) {  // NOLINT(concurrency-mt-unsafe)
      return static_cast<std::uint32_t>(std::strtoul(env, nullptr, 10) % 231);
    }
    std::random_device random;
    const auto pid = static_cast<std::uint32_t>(getpid());
    return (pid * 2654435761u ^ random()) % 231u;
  }();
  return id;
}

DdsDomainConfig TestDomain() {
  (void)kLoopbackUriSet;
  return DdsDomainConfig{TestDomainId(), ""};
}

std::string UniqueId(std::string_view base) {
  return std::string(base) + "-" + std::to_string(getpid());
}

std::uint32_t UniqueSimId() {
  return static_cast<std::uint32_t>(getpid());
}

Model TestModel() {
  Model model;
  model.name = "hmi_bridge test";
  model.dt_s = 1e-3;
  model.vessels.resize(1);
  model.vessels[0].id = UniqueId("osv");
  model.cranes.resize(2);
  model.cranes[0].id = UniqueId("crane_a");
  model.cranes[1].id = UniqueId("crane_b");
  model.payloads.resize(1);
  model.payloads[0].id = UniqueId("box");
  return model;
}

Snapshot TestSnapshot(std::int64_t step) {
  const double s = static_cast<double>(step);
  Snapshot snap;
  Outputs& o = snap.outputs;
  o.step = step;
  o.time_s = s * 1e-3;
  o.num_vessels = 1;
  o.num_cranes = 2;
  o.num_payloads = 1;
  VesselOutputs& v = o.vessels[0];
  v.X_WV.p_AB = Vec3(1.0 + s, 2.0 + s, 3.0 + s);
  v.X_WV.q_AB = Quat(0.9, 0.1 + 1e-3 * s, 0.2, 0.3);
  v.rpy_WV = {0.01 * s, 0.02, 0.03};
  v.v_WV_W = Vec3(4.0, 5.0, 6.0 + s);
  v.w_WV_W = Vec3(7.0, 8.0 + s, 9.0);
  for (int c = 0; c < 2; ++c) {
    CraneOutputs& k = o.cranes[static_cast<std::size_t>(c)];
    const double b = 100.0 * (c + 1) + s;
    k.slew_rad = b + 0.1;
    k.slew_rate_radps = b + 0.2;
    k.luff_rad = b + 0.3;
    k.luff_rate_radps = b + 0.4;
    k.paid_out_m = b + 0.5;
    k.paid_out_rate_mps = b + 0.6;
    k.tension_N = b + 0.7;
    k.max_tension_N = b + 0.8;
    k.static_load_N = b + 0.9;
    k.daf = b + 1.0;
    k.slack = (step + c) % 2 == 0;
    k.p_WT = Vec3(b + 1.1, b + 1.2, b + 1.3);
    k.p_WA = Vec3(b + 1.4, b + 1.5, b + 1.6);
    k.command.slew = 0.25;
    k.command.luff = -0.5;
    k.command.hoist = 0.75 * (c == 0 ? 1.0 : -1.0);
    k.command.emergency_stop = c == 1;
  }
  PayloadOutputs& p = o.payloads[0];
  p.X_WL.p_AB = Vec3(-1.0, -2.0, -3.0 - s);
  p.X_WL.q_AB = Quat(0.5, 0.5, -0.5, 0.5 + 1e-3 * s);
  p.rpy_WL = {-0.1, -0.2, -0.3 - s};
  p.v_WL_W = Vec3(-4.0 - s, -5.0, -6.0);
  p.w_WL_W = Vec3(-7.0, -8.0, -9.0 - s);
  snap.overruns = 3 + step;
  snap.step_cost_ns = 12345.0 + s;
  return snap;
}

std::string SourcePath(std::string_view relative) {
  return std::string(LIFTSIM_HMI_BRIDGE_SOURCE_DIR) + "/" + std::string(relative);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteFile(const std::string& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string TempPath(std::string_view name) {
  return (std::filesystem::temp_directory_path() /
          ("liftsim_hmi_bridge_" + std::to_string(getpid()) + "_" + std::string(name)))
      .string();
}

}  // namespace liftsim::hmi_bridge::test_support
