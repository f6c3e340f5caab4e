#include "liftsim/hmi_bridge/dds_config.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "test_support.h"

namespace liftsim::hmi_bridge {
namespace {

using test_support::ReadFile;
using test_support::SourcePath;
using test_support::TempPath;
using test_support::WriteFile;

TEST(DdsConfigTest, LoopbackXmlIsTheShippedFile) {
  EXPECT_EQ(LoopbackConfigXml(), ReadFile(SourcePath("config/cyclonedds-loopback.xml")));
}

TEST(DdsConfigTest, LoopbackXmlKeepsAllTrafficOnLoopback) {
  const std::string xml(LoopbackConfigXml());
  EXPECT_NE(xml.find(R"(<NetworkInterface name="lo" multicast="false"/>)"), std::string::npos);
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find(R"(<Peer Address="127.0.0.1"/>)"), std::string::npos);
  EXPECT_NE(xml.find("<ParticipantIndex>auto</ParticipantIndex>"), std::string::npos);
  EXPECT_NE(xml.find("<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>"), std::string::npos);
  // One interface and one peer, nothing else that could name an address.
  EXPECT_EQ(xml.find("<NetworkInterface"), xml.rfind("<NetworkInterface"));
  EXPECT_EQ(xml.find("<Peer "), xml.rfind("<Peer "));
  EXPECT_EQ(xml.find("Multicast>true"), std::string::npos);
  EXPECT_EQ(xml.find("autodetermine"), std::string::npos);
}

TEST(DdsConfigTest, NoPathMeansTheLoopbackXml) {
  EXPECT_EQ(DdsConfigText(DdsDomainConfig{7, ""}), LoopbackConfigXml());
}

TEST(DdsConfigTest, APathMeansThatFilesContents) {
  const std::string path = TempPath("config_test.xml");
  const std::string text = "<CycloneDDS><Domain id=\"any\"/></CycloneDDS>\n";
  WriteFile(path, text);
  EXPECT_EQ(DdsConfigText(DdsDomainConfig{0, path}), text);
  std::remove(path.c_str());
}

TEST(DdsConfigTest, AMissingFileThrowsNamingIt) {
  const std::string path = TempPath("does_not_exist.xml");
  try {
    DdsConfigText(DdsDomainConfig{0, path});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
  }
}

TEST(DdsConfigTest, AnEmptyFileThrows) {
  // Cyclone would take an empty configuration as "defaults": multicast on every interface.
  const std::string path = TempPath("empty.xml");
  WriteFile(path, "");
  EXPECT_THROW(DdsConfigText(DdsDomainConfig{0, path}), std::runtime_error);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace liftsim::hmi_bridge
