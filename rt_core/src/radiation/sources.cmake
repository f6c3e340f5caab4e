# Radiation sources and tests (included from rt_core/CMakeLists.txt).
target_sources(liftsim_rt_core PRIVATE
  src/radiation/retardation.cc
  src/radiation/rational_fit.cc
  src/radiation/radiation_model.cc
  src/radiation/convolution.cc
)

if(LIFTSIM_BUILD_TESTS)
  foreach(t retardation rational_fit radiation_model convolution)
    liftsim_add_test(NAME rt_core_radiation_${t}_test SOURCES test/radiation/${t}_test.cc
                     LIBS liftsim::rt_core LABELS unit)
  endforeach()
endif()
