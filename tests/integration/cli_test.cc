// The command line: every command has --help; bad input gives a non-zero exit and one line.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "subprocess.h"

namespace liftsim {
namespace {

int Lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Cli, EveryCommandHasHelp) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--help"},
                                               {"run", "--help"},
                                               {"demo", "--help"},
                                               {"validate", "--help"},
                                               {"replay", "--help"},
                                               {"replay", "info", "--help"}}) {
    std::vector<std::string> argv{LIFTSIM_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    const testing::ProcessResult r = testing::RunProcess(argv);
    EXPECT_EQ(r.exit_code, 0) << args.front();
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

TEST(Cli, BadInputGivesOneLineAndNonZeroExit) {
  const std::string scenario = LIFTSIM_SCENARIO_DIR "/osv_lift_in_air.yaml";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "/no/such/file.yaml"},
        {"run", scenario, "--mode", "sideways"},
        {"run", scenario, "--mode", "fast"},  // no duration
        {"run", scenario, "--can", "udp://10.1.2.3:20000", "--duration", "1"},
        {"run", scenario, "--can", "bogus:thing", "--duration", "1"},
        {"run", scenario, "--can", "candump:/no/such.log", "--duration", "1"},
        {"replay", "info", "/no/such.mcap"},
        {"frobnicate"}}) {
    std::vector<std::string> argv{LIFTSIM_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    const testing::ProcessResult r = testing::RunProcess(argv);
    EXPECT_NE(r.exit_code, 0) << args.back();
    EXPECT_EQ(Lines(r.err), 1) << args.back() << ": " << r.err;
  }
}

TEST(Cli, ValidateAcceptsTheDefaultAndNamesFileLineAndKeyOfErrors) {
  const testing::ProcessResult ok = testing::RunProcess(
      {LIFTSIM_BINARY, "validate", LIFTSIM_SCENARIO_DIR "/osv_lift_in_air.yaml"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("ok"), std::string::npos);

  const std::string bad = ::testing::TempDir() + "/liftsim_cli_bad.yaml";
  {
    std::ifstream in(LIFTSIM_SCENARIO_DIR "/osv_lift_in_air.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto pos = text.find("boom_length_m");
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, 13, "boom_lenght_m");
    std::ofstream(bad) << text;
  }
  const testing::ProcessResult r = testing::RunProcess({LIFTSIM_BINARY, "validate", bad});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("boom_lenght_m"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace liftsim
