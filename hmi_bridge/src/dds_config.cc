#include "liftsim/hmi_bridge/dds_config.h"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "loopback_config_text.h"

namespace liftsim::hmi_bridge {

std::string_view LoopbackConfigXml() {
  return {embedded::kLoopbackConfig, embedded::kLoopbackConfigSize};
}

std::string DdsConfigText(const DdsDomainConfig& config) {
  if (config.config_path.empty()) return std::string(LoopbackConfigXml());
  std::ifstream in(config.config_path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read DDS configuration file '" + config.config_path +
                             "': " + std::generic_category().message(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw std::runtime_error("cannot read DDS configuration file '" + config.config_path +
                             "': read error");
  }
  if (text.view().empty()) {
    // An empty string would make Cyclone fall back to its defaults (multicast on every
    // interface), which is not what a caller naming a file means.
    throw std::runtime_error("cannot read DDS configuration file '" + config.config_path +
                             "': the file is empty");
  }
  return std::move(text).str();
}

}  // namespace liftsim::hmi_bridge
