#include "liftsim/hmi_bridge/dds_domain.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "liftsim.h"
#include "test_support.h"

namespace liftsim::hmi_bridge {
namespace {

using test_support::ReadFile;
using test_support::TempPath;
using test_support::TestDomain;
using test_support::WriteFile;

// The loopback configuration with Cyclone's tracing of its configuration and network setup.
std::string LoopbackWithTracing(const std::string& log_path) {
  std::string xml(LoopbackConfigXml());
  const std::size_t at = xml.find("</Domain>");
  xml.insert(at, "  <Tracing><Category>config,discovery</Category><OutputFile>" + log_path +
                     "</OutputFile></Tracing>\n  ");
  return xml;
}

// The first line of `text` containing `what` ("" if none).
std::string LineWith(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', at) + 1;  // npos + 1 == 0
  return text.substr(begin, text.find('\n', at) - begin);
}

TEST(DdsDomainTest, CreatesAParticipantOnTheRequestedDomain) {
  DdsParticipant participant(TestDomain());
  EXPECT_GT(participant.handle(), 0);
  EXPECT_EQ(participant.domain_id(), TestDomain().domain_id);
  dds_domainid_t id = 0;
  ASSERT_EQ(dds_get_domainid(participant.handle(), &id), DDS_RETCODE_OK);
  EXPECT_EQ(id, TestDomain().domain_id);
}

TEST(DdsDomainTest, TheDomainIsCreatedExplicitlyBeforeTheParticipant) {
  // Were the participant created on an implicit domain (CYCLONEDDS_URI or Cyclone's defaults),
  // dds_create_domain would fail the same way; what shows it is ours is the next test's trace.
  DdsParticipant participant(TestDomain());
  const dds_entity_t again = dds_create_domain(TestDomain().domain_id, "");
  EXPECT_EQ(again, DDS_RETCODE_PRECONDITION_NOT_MET);
  if (again > 0) dds_delete(again);
}

TEST(DdsDomainTest, TheLoopbackConfigurationSelectsOnlyTheLoopbackInterface) {
  const std::string log = TempPath("cyclone_trace.log");
  const std::string config = TempPath("traced.xml");
  WriteFile(config, LoopbackWithTracing(log));
  {
    DdsParticipant participant(DdsDomainConfig{TestDomain().domain_id, config});
    ASSERT_GT(participant.handle(), 0);
  }
  const std::string trace = ReadFile(log);
  // Cyclone traces the interfaces it found, then the ones it selected, its own address and the
  // unicast discovery addresses it will probe.
  const std::string selected = LineWith(trace, "selected interfaces:");
  EXPECT_NE(selected.find("selected interfaces: lo (index"), std::string::npos) << selected;
  EXPECT_EQ(selected.find("(index"), selected.rfind("(index")) << "more than one: " << selected;
  EXPECT_NE(LineWith(trace, "ownip:").find("ownip: udp/127.0.0.1"), std::string::npos);
  const std::string peers = LineWith(trace, "add_peer_addresses:");
  EXPECT_NE(peers.find("add udp/127.0.0.1:"), std::string::npos) << peers;
  EXPECT_EQ(peers.find("udp/", peers.find("udp/") + 1), std::string::npos) << peers;
  std::remove(log.c_str());
  std::remove(config.c_str());
}

TEST(DdsDomainTest, ParticipantsOnOneDomainShareIt) {
  auto first = std::make_unique<DdsParticipant>(TestDomain());
  DdsParticipant second(TestDomain());
  EXPECT_NE(first->handle(), second.handle());
  first.reset();  // the domain stays: `second` still uses it
  dds_domainid_t id = 0;
  EXPECT_EQ(dds_get_domainid(second.handle(), &id), DDS_RETCODE_OK);
  const dds_entity_t topic = dds_create_topic(second.handle(), &liftsim_Vec3_desc,
                                              "liftsim_domain_test", nullptr, nullptr);
  EXPECT_GT(topic, 0);
}

TEST(DdsDomainTest, TheLastParticipantGoneDeletesTheDomain) {
  { DdsParticipant participant(TestDomain()); }
  // Deleted: the id can be created anew, here with another configuration.
  const std::string config = TempPath("again.xml");
  WriteFile(config, std::string(LoopbackConfigXml()) + "\n");
  const DdsDomainConfig other{TestDomain().domain_id, config};
  EXPECT_NO_THROW(DdsParticipant{other});
  std::remove(config.c_str());
}

TEST(DdsDomainTest, RefusesAnOpenDomainWithAnotherConfiguration) {
  DdsParticipant participant(TestDomain());
  const std::string config = TempPath("other.xml");
  WriteFile(config, std::string(LoopbackConfigXml()) + "<!-- another -->\n");
  const DdsDomainConfig other{TestDomain().domain_id, config};
  EXPECT_THROW(DdsParticipant{other}, std::runtime_error);
  std::remove(config.c_str());
}

TEST(DdsDomainTest, AnInvalidConfigurationThrows) {
  const std::string config = TempPath("invalid.xml");
  WriteFile(config,
            "<CycloneDDS><Domain id=\"any\"><General><NoSuchSetting>1</NoSuchSetting>"
            "</General></Domain></CycloneDDS>");
  try {
    DdsParticipant participant(DdsDomainConfig{TestDomain().domain_id, config});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create DDS domain"), std::string::npos)
        << e.what();
  }
  std::remove(config.c_str());
  // And the failure left nothing behind.
  EXPECT_NO_THROW(DdsParticipant{TestDomain()});
}

}  // namespace
}  // namespace liftsim::hmi_bridge
