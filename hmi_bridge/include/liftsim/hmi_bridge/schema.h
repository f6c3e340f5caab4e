#pragma once
// The MCAP schema of the DDS channels: schema encoding `omgidl`, schema name the scoped type name
// (topics.h), schema data the text of idl/liftsim.idl, embedded at build time. The text is
// self-contained (no preprocessor lines, every struct annotated @final), as standard MCAP readers
// require; one text defines every type, and a reader picks the one the schema name names.

#include <string_view>

namespace liftsim::hmi_bridge {

inline constexpr std::string_view kSchemaEncoding = "omgidl";
inline constexpr std::string_view kMessageEncoding = "cdr";

// The text of idl/liftsim.idl as it was when this library was built.
std::string_view IdlSchemaText();

}  // namespace liftsim::hmi_bridge
