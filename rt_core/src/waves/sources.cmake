# Sea state sources and tests (included from rt_core/CMakeLists.txt).
set(LIFTSIM_WAVES_SOURCES
  src/waves/det_math.cc
  src/waves/dispersion.cc
  src/waves/spectrum.cc
  src/waves/spreading.cc
  src/waves/sea_state.cc
  src/waves/wave_field.cc
)
target_sources(liftsim_rt_core PRIVATE ${LIFTSIM_WAVES_SOURCES})
# Determinism across builds and machines: no fused multiply-add contraction in the waves code
# (docs/waves.md, "Determinism"). GCC and Clang both accept the flag.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${LIFTSIM_WAVES_SOURCES} TARGET_DIRECTORY liftsim_rt_core
                              PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
endif()

if(LIFTSIM_BUILD_TESTS)
  foreach(t det_math dispersion spectrum spreading prng sea_state wave_field)
    liftsim_add_test(NAME rt_core_waves_${t}_test SOURCES test/waves/${t}_test.cc
                     LIBS liftsim::rt_core LABELS unit)
  endforeach()
endif()
