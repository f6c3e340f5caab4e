#pragma once
// The DDS topics liftsim publishes, with their scoped type names (idl/liftsim.idl). The type name
// is what DDS matches on (`liftsim::CraneState` for every vendor) and the MCAP schema name of the
// recorded channel; the topic name is the DDS topic and the MCAP channel topic.

#include <array>
#include <string_view>

namespace liftsim::hmi_bridge {

struct TopicInfo {
  std::string_view topic;      // DDS topic name
  std::string_view type_name;  // scoped IDL type name
};

inline constexpr TopicInfo kSimStatusTopic{"liftsim/SimStatus", "liftsim::SimStatus"};
inline constexpr TopicInfo kVesselStateTopic{"liftsim/VesselState", "liftsim::VesselState"};
inline constexpr TopicInfo kCraneStateTopic{"liftsim/CraneState", "liftsim::CraneState"};
inline constexpr TopicInfo kPayloadStateTopic{"liftsim/PayloadState", "liftsim::PayloadState"};

// Every topic DdsPublisher writes, in the order it writes them for one snapshot.
inline constexpr std::array<TopicInfo, 4> kPublishedTopics{kSimStatusTopic, kVesselStateTopic,
                                                           kCraneStateTopic, kPayloadStateTopic};

}  // namespace liftsim::hmi_bridge
