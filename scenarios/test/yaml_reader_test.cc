#include "yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace liftsim::scenarios::internal {
namespace {

using ::testing::HasSubstr;

TEST(EditDistanceTest, CountsEditsIgnoringCase) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("abc", ""), 3);
  EXPECT_EQ(EditDistance("boom_lenght_m", "boom_length_m"), 1);  // one transposition
  EXPECT_EQ(EditDistance("EA_N", "ea_N"), 0);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
}

TEST(ClosestMatchTest, SuggestsLikelyTypos) {
  const std::vector<std::string> keys = {"id", "boom_foot_m", "boom_length_m", "slew", "luff"};
  EXPECT_EQ(ClosestMatch("boom_lenght_m", keys), "boom_length_m");
  EXPECT_EQ(ClosestMatch("boom_length", keys), "boom_length_m");
  EXPECT_EQ(ClosestMatch("boom_length_ft", keys), "boom_length_m");
  EXPECT_EQ(ClosestMatch("Slew", keys), "slew");
  EXPECT_EQ(ClosestMatch("lufff", keys), "luff");
  EXPECT_EQ(ClosestMatch("colour", keys), "");
  EXPECT_EQ(ClosestMatch("x", keys), "");
  EXPECT_EQ(ClosestMatch("dt", {"dt_s", "gravity_mps2"}), "dt_s");
  EXPECT_EQ(ClosestMatch("anything", {}), "");
}

TEST(ParseNumberTest, AcceptsPlainDecimalsOnly) {
  EXPECT_EQ(ParseNumber(YAML::Load("1.0e9")), 1.0e9);
  EXPECT_EQ(ParseNumber(YAML::Load("-.5")), -0.5);
  EXPECT_EQ(ParseNumber(YAML::Load("+3")), 3.0);
  EXPECT_EQ(ParseNumber(YAML::Load("42")), 42.0);
  EXPECT_EQ(ParseNumber(YAML::Load("!!float 1")), 1.0);
  for (const char* bad : {"'1'", "\"1\"", ".inf", "-.inf", ".nan", "nan", "inf", "0x10", "1_0",
                          "1e999", "1,5", "--1", "+-1", "-", "~", "[1]", "{a: 1}", "yes"}) {
    EXPECT_FALSE(ParseNumber(YAML::Load(bad)).has_value()) << bad;
  }
}

TEST(ParseIntegerTest, AcceptsDecimalIntegersOnly) {
  EXPECT_EQ(ParseInteger(YAML::Load("1")), 1);
  EXPECT_EQ(ParseInteger(YAML::Load("-12")), -12);
  for (const char* bad : {"1.0", "'1'", "0x1", "1e3", "one"}) {
    EXPECT_FALSE(ParseInteger(YAML::Load(bad)).has_value()) << bad;
  }
}

TEST(FormatNumberTest, IsShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(0.001), "0.001");
  EXPECT_EQ(FormatNumber(-20.0), "-20");
  EXPECT_EQ(FormatNumber(0.1000001), "0.1000001");
}

TEST(DescribeTest, NamesTheKindOfValue) {
  EXPECT_EQ(Describe(YAML::Load("{a: 1}")), "a mapping");
  EXPECT_EQ(Describe(YAML::Load("[1]")), "a list");
  EXPECT_EQ(Describe(YAML::Load("~")), "no value");
  EXPECT_EQ(Describe(YAML::Node(YAML::NodeType::Undefined)), "no value");
  EXPECT_EQ(Describe(YAML::Load("abc")), "'abc'");
  EXPECT_EQ(Describe(YAML::Load("\"30\"")), "the quoted string \"30\"");
}

TEST(ScanDocumentsTest, FindsDocumentStarts) {
  EXPECT_TRUE(ScanDocuments("", 3).starts.empty());
  EXPECT_EQ(ScanDocuments("a: 1\n", 3).starts.size(), 1u);
  const DocumentScan two = ScanDocuments("a: 1\n---\nb: 2\n---\nc: 3\n", 2);
  ASSERT_EQ(two.starts.size(), 2u);  // bounded
  EXPECT_EQ(two.starts[1].line, 1);
  EXPECT_FALSE(two.stuck);
  EXPECT_THROW(ScanDocuments("a: [1\n", 3), YAML::ParserException);
}

TEST(ScanDocumentsTest, DetectsAParserThatStopsAdvancing) {
  const DocumentScan scan = ScanDocuments("\n,\na: 1\n", 3);
  EXPECT_TRUE(scan.stuck);
  ASSERT_FALSE(scan.starts.empty());
  EXPECT_EQ(scan.starts.back().line, 1);
}

TEST(ErrorSinkTest, ReportsOneBasedPositionsInFileOrder) {
  ErrorSink sink("f.yaml");
  const YAML::Node doc = YAML::Load("a: 1\nb: 2\n");
  sink.Add(doc["b"].Mark(), "b", "second");
  sink.Add(doc["a"].Mark(), "a", "first");
  sink.AddWithoutPosition("", "whole file");
  EXPECT_EQ(sink.count(), 3u);
  const auto errors = sink.TakeSorted();
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].ToString(), "f.yaml: whole file");
  EXPECT_EQ(errors[1].ToString(), "f.yaml:1:4: a: first");
  EXPECT_EQ(errors[2].ToString(), "f.yaml:2:4: b: second");
}

TEST(MapReaderTest, ReadsTypedValues) {
  ErrorSink sink("f.yaml");
  const YAML::Node doc = YAML::Load("n: 2.5\ni: 3\ns: hello\nv: [1, 2, 3]\nm: {x: 1}\nl: [a]\n");
  const MapReader m(&sink, doc, "top", YAML::Mark(), {"n", "i", "s", "v", "m", "l", "opt"});
  ASSERT_TRUE(m.valid());
  EXPECT_EQ(m.Number("n", Need::kRequired), 2.5);
  EXPECT_EQ(m.Integer("i", Need::kRequired), 3);
  EXPECT_EQ(m.String("s", Need::kRequired), "hello");
  EXPECT_EQ(m.Numbers("v", Need::kRequired, 3), (std::vector<double>{1, 2, 3}));
  const auto child = m.Map("m", Need::kRequired, {"x"});
  ASSERT_TRUE(child.has_value());
  EXPECT_EQ(child->path(), "top.m");
  EXPECT_EQ(child->Number("x", Need::kRequired), 1.0);
  EXPECT_TRUE(m.List("l", Need::kRequired).has_value());
  EXPECT_FALSE(m.Number("opt", Need::kOptional).has_value());
  EXPECT_EQ(sink.count(), 0u);
  EXPECT_EQ(m.PathOf("n"), "top.n");
}

TEST(MapReaderTest, ReportsEveryProblemOfAMapping) {
  ErrorSink sink("f.yaml");
  const YAML::Node doc = YAML::Load("a: 1\na: 2\nbb: x\n[k]: 1\nc:\nlst:\n  - 1\n");
  const MapReader m(&sink, doc, "", YAML::Mark(), {"a", "b", "c", "lst", "req"});
  ASSERT_TRUE(m.valid());
  EXPECT_FALSE(m.Number("c", Need::kRequired).has_value());    // empty value
  EXPECT_FALSE(m.Number("req", Need::kRequired).has_value());  // missing
  EXPECT_FALSE(m.Number("lst", Need::kRequired).has_value());  // a list
  const auto errors = sink.TakeSorted();
  ASSERT_EQ(errors.size(), 6u) << FormatErrors(errors);
  EXPECT_EQ(errors[0].ToString(), "f.yaml:1:1: req: missing required key 'req'");
  EXPECT_EQ(errors[1].ToString(), "f.yaml:2:1: a: duplicate key 'a' (first given at line 1)");
  EXPECT_EQ(errors[2].ToString(), "f.yaml:3:1: bb: unknown key 'bb'; did you mean 'b'?");
  EXPECT_THAT(errors[3].message, HasSubstr("keys must be plain names"));
  EXPECT_EQ(errors[3].line, 4);
  // An empty value is reported at its key, not at the next line where yaml-cpp marks it.
  EXPECT_EQ(errors[4].ToString(), "f.yaml:5:1: c: expected a finite number, got no value");
  EXPECT_EQ(errors[5].ToString(), "f.yaml:6:1: lst: expected a finite number, got a list");
}

TEST(MapReaderTest, NotAMapping) {
  ErrorSink sink("f.yaml");
  const YAML::Node doc = YAML::Load("wire: 5\n");
  const MapReader top(&sink, doc, "", YAML::Mark(), {"wire"});
  EXPECT_FALSE(top.Map("wire", Need::kRequired, {"ea_N"}).has_value());
  const auto errors = sink.TakeSorted();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].ToString(),
            "f.yaml:1:7: wire: expected a mapping (key: value lines), got '5'");
}

TEST(MapReaderTest, ListElementErrorsNameTheIndex) {
  ErrorSink sink("f.yaml");
  const YAML::Node doc = YAML::Load("v: [1, x, 3]\nw: [1, 2]\n");
  const MapReader m(&sink, doc, "p", YAML::Mark(), {"v", "w"});
  EXPECT_FALSE(m.Numbers("v", Need::kRequired, 3).has_value());
  EXPECT_FALSE(m.Numbers("w", Need::kRequired, 3).has_value());
  const auto errors = sink.TakeSorted();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].ToString(), "f.yaml:1:8: p.v[1]: expected a finite number, got 'x'");
  EXPECT_EQ(errors[1].ToString(), "f.yaml:2:1: p.w: expected a list of 3 numbers, got 2 items");
}

}  // namespace
}  // namespace liftsim::scenarios::internal
