#include "liftsim/scenarios/validator.h"

#include <gtest/gtest.h>

#include <string>

#include "liftsim/scenarios/loader.h"

namespace liftsim::scenarios {
namespace {

std::string ScenarioPath(const std::string& name) {
  return std::string(LIFTSIM_SCENARIOS_DIR) + "/" + name;
}

TEST(ValidatorTest, ShippedScenarioIsValid) {
  const auto errors = ValidateScenarioFile(ScenarioPath("osv_lift_in_air.yaml"));
  EXPECT_TRUE(errors.empty()) << FormatErrors(errors);
}

TEST(ValidatorTest, GivesTheLoadersErrors) {
  for (const char* name : {"syntax_error.yaml", "unknown_key.yaml", "wrong_type.yaml",
                           "missing_key.yaml", "out_of_range.yaml", "duplicate_id.yaml",
                           "bad_reference.yaml", "too_many_cranes.yaml", "many_errors.yaml"}) {
    const std::string path = ScenarioPath(std::string("test/data/") + name);
    const auto errors = ValidateScenarioFile(path);
    EXPECT_FALSE(errors.empty()) << name;
    EXPECT_EQ(FormatErrors(errors), FormatErrors(LoadScenarioFile(path).errors)) << name;
    for (const ScenarioError& e : errors) {
      EXPECT_EQ(e.file, path);
      EXPECT_GT(e.line, 0) << e.ToString();
    }
  }
}

TEST(ValidatorTest, Text) {
  const auto errors = ValidateScenarioText("liftsim_scenario: 1\nname: x\ncranes: 3\n", "t.yaml");
  ASSERT_EQ(errors.size(), 1u) << FormatErrors(errors);
  EXPECT_EQ(errors[0].ToString(), "t.yaml:3:9: cranes: expected a list, got '3'");
}

TEST(ValidatorTest, MissingFile) {
  const auto errors = ValidateScenarioFile("/nonexistent/x.yaml");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].ToString(), "/nonexistent/x.yaml: cannot open: no such file");
}

}  // namespace
}  // namespace liftsim::scenarios
