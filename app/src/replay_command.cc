#include "replay_command.h"

#include <cstdio>

#include "liftsim/replay/mcap_info.h"

namespace liftsim::app {

int ReplayInfoCommand(const std::string& path, bool json) {
  replay::McapInfo info;
  const replay::McapStatus status = replay::ReadMcapInfo(path, &info);
  if (!status.ok()) {
    std::fprintf(stderr, "liftsim replay info: %s\n", status.error.c_str());
    return 2;
  }
  if (json) {
    std::printf("%s\n", replay::InfoToJson(info).dump(2).c_str());
  } else {
    std::printf("%s", replay::FormatInfoText(info).c_str());
  }
  return 0;
}

}  // namespace liftsim::app
