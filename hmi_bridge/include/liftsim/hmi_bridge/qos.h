#pragma once
// The QoS liftsim's DDS writers offer and its readers request (first version; docs/dds.md).
//
//   kStatus (SimStatus):  reliable, transient-local, keep-last 1: a late joiner gets the latest
//                         status at once.
//   kState  (vessel, crane and payload state):  reliable, volatile, keep-last 1 per instance: the
//                         latest value of each entity; a slow reader loses superseded samples
//                         instead of slowing the writer. Best-effort readers match too.
//
// Writers announce XCDR1 as their only data representation (every type is @final), the encoding
// readers of other DDS vendors (Fast DDS 2.9) understand.

#include <dds/dds.h>

#include <cstdint>
#include <memory>

namespace liftsim::hmi_bridge {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const noexcept { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

enum class QosProfile { kStatus, kState };

// How long a reliable writer may block when a reader's resources are full (keep-last writers
// normally never block).
inline constexpr dds_duration_t kMaxBlockingTime = DDS_MSECS(100);

QosPtr MakeWriterQos(QosProfile profile);

// Reliable, keep-last `history_depth` per instance (so a reader polled now and then still sees
// every sample), durability matching the profile's writers.
QosPtr MakeReaderQos(QosProfile profile, std::int32_t history_depth);

}  // namespace liftsim::hmi_bridge
