# rt_core: the physics kernel (pure: no CAN, DDS, YAML or files) and the real-time executive.
add_library(liftsim_rt_core
  src/spatial.cc
  src/latency_histogram.cc
  src/model.cc
  src/box_hull.cc
  src/drive.cc
  src/crane_kinematics.cc
  src/crane_structure.cc
  src/wire.cc
  src/vessel_dynamics.cc
  src/step.cc
  src/initial_state.cc
  src/hanging_statics.cc
  src/model_contacts.cc
  src/state_hash.cc
  src/executive.cc
)
add_library(liftsim::rt_core ALIAS liftsim_rt_core)
target_include_directories(liftsim_rt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(liftsim_rt_core PUBLIC Eigen3::Eigen Threads::Threads)

if(LIFTSIM_BUILD_TESTS)
  foreach(t spatial latency_histogram spsc_ring model box_hull drive crane_kinematics crane_structure wire
            vessel_dynamics step initial_state hanging_statics model_contacts state_hash executive)
    liftsim_add_test(NAME rt_core_${t}_test SOURCES test/${t}_test.cc LIBS liftsim::rt_core
                     LABELS unit)
  endforeach()
  include(test/tsan.cmake)  # ThreadSanitizer builds of the ring and executive tests
endif()

# Sub-areas with their own source and test lists.
include(src/waves/sources.cmake)
include(src/radiation/sources.cmake)
# Areas being built up (each owns its sources.cmake; OPTIONAL until it exists).
include(src/hydrostatics/sources.cmake OPTIONAL)
include(src/crane/sources.cmake OPTIONAL)
include(src/payload/sources.cmake OPTIONAL)
include(src/vessel/sources.cmake OPTIONAL)
include(src/station_keeping/sources.cmake OPTIONAL)
include(src/contact/sources.cmake OPTIONAL)
include(src/rigging/sources.cmake OPTIONAL)
include(src/crane_control/sources.cmake OPTIONAL)
