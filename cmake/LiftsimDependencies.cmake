# Every dependency comes from a Debian 12 package (scripts/setup installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CycloneDDS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Bullet must be the double-precision build: Debian ships it as bullet-float64.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_INCLUDES ${BULLET_INCLUDE_DIRS})
set(CMAKE_REQUIRED_DEFINITIONS ${BULLET_CFLAGS_OTHER})
check_cxx_source_compiles("
#include <LinearMath/btScalar.h>
#ifndef BT_USE_DOUBLE_PRECISION
#error Bullet is not in double precision
#endif
static_assert(sizeof(btScalar) == sizeof(double), \"btScalar must be double\");
int main() { return 0; }" LIFTSIM_BULLET_IS_DOUBLE)
unset(CMAKE_REQUIRED_INCLUDES)
unset(CMAKE_REQUIRED_DEFINITIONS)
if(NOT LIFTSIM_BULLET_IS_DOUBLE)
  message(FATAL_ERROR "Bullet found, but BT_USE_DOUBLE_PRECISION is not in effect (need bullet-float64)")
endif()

if(LIFTSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(LIFTSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
