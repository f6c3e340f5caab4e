# hmi_bridge: DDS (Eclipse Cyclone DDS, C API) between the simulator and its visual clients,
# instructor stations and recorders. Types in idl/liftsim.idl; the default Cyclone configuration
# (loopback only) in config/cyclonedds-loopback.xml. See docs/dds.md.

# The generated C types (liftsim.h / liftsim.c in this directory's binary dir). Generated types
# are C, hence LANGUAGES C in the top-level project().
idlc_generate(TARGET liftsim_idl FILES idl/liftsim.idl WARNINGS no-implicit-extensibility)

# Embeds a text file as a NUL-terminated `inline constexpr char` array `k<SYMBOL>` (with
# `k<SYMBOL>Size` = its length without the NUL) in a generated header. The array is written as
# character literals rather than one string literal, so texts longer than the 4095 characters
# -Wpedantic allows in a literal are fine. Reconfigures when the input changes.
function(liftsim_hmi_bridge_embed_text input output symbol)
  file(READ ${input} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," chars "${hex}")
  string(REPLACE "'\\x0a'," "'\\x0a',\n    " chars "${chars}")  # one line per input line
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${input})
  file(CONFIGURE OUTPUT ${output} CONTENT
"// Generated from hmi_bridge/${rel} by hmi_bridge/CMakeLists.txt: do not edit.
#pragma once

#include <cstddef>

namespace liftsim::hmi_bridge::embedded {

inline constexpr char k${symbol}[] = {
    ${chars}'\\0'};
inline constexpr std::size_t k${symbol}Size = sizeof(k${symbol}) - 1;

}  // namespace liftsim::hmi_bridge::embedded
" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${input})
endfunction()

set(_embedded_dir ${CMAKE_CURRENT_BINARY_DIR}/embedded)
liftsim_hmi_bridge_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/idl/liftsim.idl
                              ${_embedded_dir}/liftsim_idl_text.h LiftsimIdl)
liftsim_hmi_bridge_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/config/cyclonedds-loopback.xml
                              ${_embedded_dir}/loopback_config_text.h LoopbackConfig)

add_library(liftsim_hmi_bridge
  src/schema.cc
  src/dds_config.cc
  src/dds_domain.cc
  src/qos.cc
  src/conversions.cc
  src/dds_publisher.cc
  src/dds_writer_thread.cc
  src/dds_reader.cc
)
add_library(liftsim::hmi_bridge ALIAS liftsim_hmi_bridge)
target_include_directories(liftsim_hmi_bridge
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
         ${CMAKE_CURRENT_BINARY_DIR}  # the generated liftsim.h
  PRIVATE ${_embedded_dir})
# liftsim_idl is an INTERFACE library whose INTERFACE_SOURCES carry the generated liftsim.c:
# linked PRIVATE, the C file is compiled into this library only (not again into every consumer).
target_link_libraries(liftsim_hmi_bridge
  PUBLIC liftsim::rt_core CycloneDDS::ddsc
  PRIVATE liftsim_idl Threads::Threads)

if(LIFTSIM_BUILD_TESTS)
  # Shared by the tests: a private DDS domain id per test process and a small model.
  add_library(liftsim_hmi_bridge_test_support STATIC test/test_support.cc)
  target_include_directories(liftsim_hmi_bridge_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(liftsim_hmi_bridge_test_support PUBLIC liftsim::hmi_bridge)
  target_compile_definitions(liftsim_hmi_bridge_test_support PRIVATE
                             LIFTSIM_HMI_BRIDGE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  foreach(t schema dds_config dds_domain qos conversions dds_publisher dds_writer_thread dds_reader)
    liftsim_add_test(NAME hmi_bridge_${t}_test SOURCES test/${t}_test.cc
                     LIBS liftsim_hmi_bridge_test_support liftsim::hmi_bridge LABELS unit)
  endforeach()
endif()
