#include "liftsim/hmi_bridge/schema.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "liftsim/hmi_bridge/dds_types.h"
#include "liftsim/hmi_bridge/topics.h"
#include "test_support.h"

namespace liftsim::hmi_bridge {
namespace {

// The IDL text with `//` and `/* */` comments replaced by blanks.
std::string WithoutComments(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n')
        ++i;
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string_view::npos ? text.size() : end + 2;
      out += ' ';
    } else {
      out += text[i++];
    }
  }
  return out;
}

TEST(SchemaTest, IsTheTextOfTheIdlFile) {
  EXPECT_EQ(IdlSchemaText(), test_support::ReadFile(test_support::SourcePath("idl/liftsim.idl")));
}

TEST(SchemaTest, HasNoPreprocessorLines) {
  std::istringstream lines{std::string(IdlSchemaText())};
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    const std::size_t first = line.find_first_not_of(" \t");
    EXPECT_FALSE(first != std::string::npos && line[first] == '#') << "line " << n << ": " << line;
  }
  EXPECT_GT(n, 50);
}

TEST(SchemaTest, EveryStructIsAnnotatedFinal) {
  const std::string code = WithoutComments(IdlSchemaText());
  const auto is_word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  std::vector<std::string> structs;
  for (std::size_t at = code.find("struct"); at != std::string::npos;
       at = code.find("struct", at + 1)) {
    if ((at > 0 && is_word(code[at - 1])) || is_word(code[at + 6])) continue;  // not the keyword
    // The name after the keyword, the token before it.
    std::size_t name_begin = code.find_first_not_of(" \t\n", at + 6);
    std::size_t name_end = name_begin;
    while (name_end < code.size() && is_word(code[name_end]))
      ++name_end;
    const std::string name = code.substr(name_begin, name_end - name_begin);
    structs.push_back(name);
    const std::size_t before_end = code.find_last_not_of(" \t\n", at - 1);
    std::size_t before_begin = before_end;
    while (before_begin > 0 && !std::isspace(static_cast<unsigned char>(code[before_begin - 1]))) {
      --before_begin;
    }
    EXPECT_EQ(code.substr(before_begin, before_end + 1 - before_begin), "@final") << name;
    EXPECT_EQ(code.substr(name_end, 2), " {") << name;  // a definition, not a declaration
  }
  EXPECT_EQ(structs, (std::vector<std::string>{"Vec3", "Quaternion", "SimStatus", "VesselState",
                                               "CraneState", "PayloadState"}));
}

TEST(SchemaTest, AvoidsWhatStandardMcapReadersReject) {
  const std::string code = WithoutComments(IdlSchemaText());
  EXPECT_EQ(code.find('#'), std::string::npos);
  EXPECT_EQ(code.find("::"), std::string::npos);  // no scoped (let alone ::-prefixed) names
  EXPECT_EQ(code.find("map"), std::string::npos);
  EXPECT_EQ(code.find("const "), std::string::npos);
  EXPECT_EQ(code.find("typedef"), std::string::npos);
  EXPECT_NE(code.find("module liftsim {"), std::string::npos);
}

TEST(SchemaTest, DefinesEveryPublishedTypeUnderItsScopedName) {
  const std::string code = WithoutComments(IdlSchemaText());
  for (const TopicInfo& t : kPublishedTopics) {
    ASSERT_EQ(t.type_name.substr(0, 9), "liftsim::");
    const std::string name(t.type_name.substr(9));
    EXPECT_NE(code.find("struct " + name + " {"), std::string::npos) << name;
  }
}

TEST(SchemaTest, TopicTypeNamesAreTheGeneratedDescriptorsNames) {
  EXPECT_STREQ(DdsTopicTraits<liftsim_SimStatus>::descriptor()->m_typename, "liftsim::SimStatus");
  EXPECT_STREQ(DdsTopicTraits<liftsim_VesselState>::descriptor()->m_typename,
               "liftsim::VesselState");
  EXPECT_STREQ(DdsTopicTraits<liftsim_CraneState>::descriptor()->m_typename, "liftsim::CraneState");
  EXPECT_STREQ(DdsTopicTraits<liftsim_PayloadState>::descriptor()->m_typename,
               "liftsim::PayloadState");
  EXPECT_EQ(DdsTopicTraits<liftsim_CraneState>::kTopic.type_name, kCraneStateTopic.type_name);
}

TEST(SchemaTest, EncodingsAreTheMcapNames) {
  EXPECT_EQ(kSchemaEncoding, "omgidl");
  EXPECT_EQ(kMessageEncoding, "cdr");
}

}  // namespace
}  // namespace liftsim::hmi_bridge
