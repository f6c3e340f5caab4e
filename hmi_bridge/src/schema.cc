#include "liftsim/hmi_bridge/schema.h"

#include "liftsim_idl_text.h"

namespace liftsim::hmi_bridge {

std::string_view IdlSchemaText() {
  return {embedded::kLiftsimIdl, embedded::kLiftsimIdlSize};
}

}  // namespace liftsim::hmi_bridge
