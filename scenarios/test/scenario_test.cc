#include "liftsim/scenarios/scenario.h"

#include <gtest/gtest.h>

namespace liftsim::scenarios {
namespace {

TEST(ScenarioErrorTest, ToStringHasFileLineColumnKeyMessage) {
  const ScenarioError e{"scenarios/a.yaml", 12, 5, "cranes[0].wire.ea_N", "must be > 0 (got 0)"};
  EXPECT_EQ(e.ToString(), "scenarios/a.yaml:12:5: cranes[0].wire.ea_N: must be > 0 (got 0)");
}

TEST(ScenarioErrorTest, ToStringLeavesOutEmptyKeyAndMissingPosition) {
  EXPECT_EQ((ScenarioError{"a.yaml", 3, 7, "", "YAML syntax error: illegal flow end"}).ToString(),
            "a.yaml:3:7: YAML syntax error: illegal flow end");
  EXPECT_EQ((ScenarioError{"a.yaml", 0, 0, "", "cannot open: no such file"}).ToString(),
            "a.yaml: cannot open: no such file");
  EXPECT_EQ((ScenarioError{"a.yaml", 0, 0, "cranes", "x"}).ToString(), "a.yaml: cranes: x");
}

TEST(ScenarioErrorTest, FormatErrorsGivesOneLineEach) {
  const std::vector<ScenarioError> errors = {{"a.yaml", 1, 1, "name", "must not be empty"},
                                             {"a.yaml", 2, 3, "", "m"}};
  EXPECT_EQ(FormatErrors(errors), "a.yaml:1:1: name: must not be empty\na.yaml:2:3: m\n");
  EXPECT_EQ(FormatErrors({}), "");
}

TEST(LoadResultTest, OkMeansAScenario) {
  LoadResult r;
  EXPECT_FALSE(r.ok());
  r.scenario = Scenario{};
  EXPECT_TRUE(r.ok());
}

}  // namespace
}  // namespace liftsim::scenarios
