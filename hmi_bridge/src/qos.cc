#include "liftsim/hmi_bridge/qos.h"

namespace liftsim::hmi_bridge {

namespace {

dds_durability_kind_t DurabilityOf(QosProfile profile) {
  return profile == QosProfile::kStatus ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE;
}

}  // namespace

QosPtr MakeWriterQos(QosProfile profile) {
  QosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, kMaxBlockingTime);
  dds_qset_durability(qos.get(), DurabilityOf(profile));
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  return qos;
}

QosPtr MakeReaderQos(QosProfile profile, std::int32_t history_depth) {
  QosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, kMaxBlockingTime);
  dds_qset_durability(qos.get(), DurabilityOf(profile));
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, history_depth < 1 ? 1 : history_depth);
  return qos;
}

}  // namespace liftsim::hmi_bridge
