// The same scenario run twice in fast mode with the same candump input gives byte-identical CSV;
// a different input gives a different file (so the comparison can fail).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "liftsim/io/bjm.h"
#include "liftsim/io/candump_log.h"
#include "liftsim/io/j1939.h"
#include "subprocess.h"

namespace liftsim {
namespace {

// A joystick session: 20 ms frames of slewing, luffing and hoisting sticks for `seconds`.
void WriteJoystickLog(const std::string& path, double seconds, double gain) {
  std::ofstream f(path);
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  for (int i = 0; i * 0.02 < seconds; ++i) {
    const double t = i * 0.02;
    io::TimedCanFrame bjm1{io::EncodeBjmFrame(io::kPgnBjm1, 0x33,
                                              io::BjmFieldsFromAxes(gain * std::sin(0.5 * t),
                                                                    0.3 * std::cos(0.3 * t))),
                           t0 + i * 20'000'000};
    io::TimedCanFrame bjm2{
        io::EncodeBjmFrame(io::kPgnBjm2, 0x33, io::BjmFieldsFromAxes(0.0, -0.4 * gain)),
        t0 + i * 20'000'000 + 1'000'000};
    f << io::FormatCandumpLine(bjm1, "can0") << "\n" << io::FormatCandumpLine(bjm2, "can0") << "\n";
  }
}

testing::ProcessResult RunFast(const std::string& log, const std::string& csv) {
  return testing::RunProcess({LIFTSIM_BINARY, "run", LIFTSIM_SCENARIO_DIR "/osv_lift_in_air.yaml",
                              "--mode", "fast", "--duration", "30", "--can", "candump:" + log,
                              "--no-dds", "--csv", csv, "--csv-rate", "100", "--no-status"});
}

TEST(FastModeDeterminism, SameCandumpInputGivesByteIdenticalCsv) {
  const std::string dir =
      ::testing::TempDir() + "/liftsim_determinism_" + std::to_string(testing::TestDomainId());
  const std::string log = dir + ".log";
  const std::string other_log = dir + ".other.log";
  WriteJoystickLog(log, 25.0, 0.8);
  WriteJoystickLog(other_log, 25.0, 0.7);

  const testing::ProcessResult a = RunFast(log, dir + ".a.csv");
  ASSERT_EQ(a.exit_code, 0) << a.out << a.err;
  const testing::ProcessResult b = RunFast(log, dir + ".b.csv");
  ASSERT_EQ(b.exit_code, 0) << b.out << b.err;
  const testing::ProcessResult c = RunFast(other_log, dir + ".c.csv");
  ASSERT_EQ(c.exit_code, 0) << c.out << c.err;

  const std::string csv_a = testing::ReadFile(dir + ".a.csv");
  const std::string csv_b = testing::ReadFile(dir + ".b.csv");
  const std::string csv_c = testing::ReadFile(dir + ".c.csv");
  // 30 s at 100 Hz plus the initial row, plus the header.
  EXPECT_EQ(std::count(csv_a.begin(), csv_a.end(), '\n'), 3002);
  EXPECT_TRUE(csv_a == csv_b) << "two fast runs with the same input differ";
  EXPECT_FALSE(csv_a == csv_c) << "a different joystick input gave the same CSV";
}

}  // namespace
}  // namespace liftsim
