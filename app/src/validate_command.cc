#include "validate_command.h"

#include <cstdio>

#include "liftsim/scenarios/loader.h"

namespace liftsim::app {

int ValidateCommand(const std::string& path) {
  const scenarios::LoadResult r = scenarios::LoadScenarioFile(path);
  if (!r.ok()) {
    std::fprintf(stderr, "%s", scenarios::FormatErrors(r.errors).c_str());
    std::fprintf(stderr, "liftsim validate: %s: %zu error%s\n", path.c_str(), r.errors.size(),
                 r.errors.size() == 1 ? "" : "s");
    return 2;
  }
  const Model& m = r.scenario->model;
  std::printf("%s: ok: scenario '%s', dt %.6g s, %zu vessel%s, %zu crane%s, %zu payload%s\n",
              path.c_str(), m.name.c_str(), m.dt_s, m.vessels.size(),
              m.vessels.size() == 1 ? "" : "s", m.cranes.size(), m.cranes.size() == 1 ? "" : "s",
              m.payloads.size(), m.payloads.size() == 1 ? "" : "s");
  return 0;
}

}  // namespace liftsim::app
