#include "liftsim/hmi_bridge/qos.h"

#include <gtest/gtest.h>

namespace liftsim::hmi_bridge {
namespace {

struct Policies {
  dds_reliability_kind_t reliability{};
  dds_duration_t max_blocking{};
  dds_durability_kind_t durability{};
  dds_history_kind_t history{};
  int32_t depth = 0;
};

Policies Get(const dds_qos_t* qos) {
  Policies p;
  EXPECT_TRUE(dds_qget_reliability(qos, &p.reliability, &p.max_blocking));
  EXPECT_TRUE(dds_qget_durability(qos, &p.durability));
  EXPECT_TRUE(dds_qget_history(qos, &p.history, &p.depth));
  return p;
}

TEST(QosTest, StatusWritersAreReliableTransientLocalKeepLastOne) {
  const QosPtr qos = MakeWriterQos(QosProfile::kStatus);
  const Policies p = Get(qos.get());
  EXPECT_EQ(p.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(p.max_blocking, kMaxBlockingTime);
  EXPECT_EQ(p.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(p.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(p.depth, 1);
}

TEST(QosTest, StateWritersAreReliableVolatileKeepLastOne) {
  const QosPtr qos = MakeWriterQos(QosProfile::kState);
  const Policies p = Get(qos.get());
  EXPECT_EQ(p.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(p.durability, DDS_DURABILITY_VOLATILE);
  EXPECT_EQ(p.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(p.depth, 1);
}

TEST(QosTest, WritersOfferOnlyXcdr1) {
  for (QosProfile profile : {QosProfile::kStatus, QosProfile::kState}) {
    const QosPtr qos = MakeWriterQos(profile);
    uint32_t n = 0;
    dds_data_representation_id_t* values = nullptr;
    ASSERT_TRUE(dds_qget_data_representation(qos.get(), &n, &values));
    ASSERT_EQ(n, 1u);
    EXPECT_EQ(values[0], DDS_DATA_REPRESENTATION_XCDR1);
    dds_free(values);
  }
}

TEST(QosTest, ReadersAreReliableWithTheWritersDurabilityAndADeepHistory) {
  const QosPtr status = MakeReaderQos(QosProfile::kStatus, 50);
  const Policies s = Get(status.get());
  EXPECT_EQ(s.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(s.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(s.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(s.depth, 50);

  const Policies t = Get(MakeReaderQos(QosProfile::kState, 1024).get());
  EXPECT_EQ(t.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(t.durability, DDS_DURABILITY_VOLATILE);
  EXPECT_EQ(t.depth, 1024);

  EXPECT_EQ(Get(MakeReaderQos(QosProfile::kState, 0).get()).depth, 1);  // at least one
}

}  // namespace
}  // namespace liftsim::hmi_bridge
