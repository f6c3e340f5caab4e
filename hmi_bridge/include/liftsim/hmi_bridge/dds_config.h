#pragma once
// Which DDS domain liftsim joins and with which Cyclone DDS configuration. The default keeps all
// DDS traffic on the loopback interface (config/cyclonedds-loopback.xml, embedded at build time);
// a caller that wants anything else passes a configuration file.

#include <cstdint>
#include <string>
#include <string_view>

namespace liftsim::hmi_bridge {

struct DdsDomainConfig {
  std::uint32_t domain_id = 0;  // the `--domain N` option; 0..230 with Cyclone's port mapping
  std::string config_path;      // a Cyclone XML configuration file; empty: the loopback default
};

// The text of config/cyclonedds-loopback.xml as it was when this library was built.
std::string_view LoopbackConfigXml();

// The configuration text to create the domain with: LoopbackConfigXml() when config.config_path
// is empty, else the contents of that file. Throws std::runtime_error ("cannot read DDS
// configuration file '<path>': <reason>") when the file cannot be read or is empty.
std::string DdsConfigText(const DdsDomainConfig& config);

}  // namespace liftsim::hmi_bridge
