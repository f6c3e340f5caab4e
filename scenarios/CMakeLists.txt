# scenarios: scenario files (YAML), their loader and validator, and the scenario library (the
# *.yaml files in this directory). yaml-cpp is private: the public headers speak rt_core only.
add_library(liftsim_scenarios
  src/scenario.cc
  src/yaml_reader.cc
  src/loader.cc
  src/validator.cc
)
add_library(liftsim::scenarios ALIAS liftsim_scenarios)
target_include_directories(liftsim_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(liftsim_scenarios PUBLIC liftsim::rt_core PRIVATE yaml-cpp)

if(LIFTSIM_BUILD_TESTS)
  foreach(t scenario loader validator)
    liftsim_add_test(NAME scenarios_${t}_test SOURCES test/${t}_test.cc LIBS liftsim::scenarios
                     LABELS unit)
    target_compile_definitions(scenarios_${t}_test PRIVATE
                               LIFTSIM_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
  # The private reader (src/yaml_reader.h) is tested directly; it needs yaml-cpp itself.
  liftsim_add_test(NAME scenarios_yaml_reader_test SOURCES test/yaml_reader_test.cc
                   LIBS liftsim::scenarios yaml-cpp LABELS unit)
  target_include_directories(scenarios_yaml_reader_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
include(src/hydro/sources.cmake)
