# The libFuzzer build of liftsim's fuzz targets: a standalone project, configured with clang by
# tests/fuzz/run_bounded.sh (docs/fuzzing.md). It compiles the harnesses and the sources that
# read untrusted bytes (io, the MCAP reader, the scenario loader and hydro readers) with
# -fsanitize=fuzzer-no-link,address,undefined and links them with libFuzzer; the physics kernel
# comes prebuilt from the main build (LIFTSIM_RT_CORE_LIBRARY). No DDS, bridge or app.
cmake_minimum_required(VERSION 3.25)
project(liftsim_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "liftsim fuzz: libFuzzer needs clang (CXX=clang++), got ${CMAKE_CXX_COMPILER_ID}")
endif()
set(LIFTSIM_RT_CORE_LIBRARY "" CACHE FILEPATH "libliftsim_rt_core.a of the main build")
if(NOT EXISTS "${LIFTSIM_RT_CORE_LIBRARY}")
  message(FATAL_ERROR "liftsim fuzz: LIFTSIM_RT_CORE_LIBRARY '${LIFTSIM_RT_CORE_LIBRARY}' does not exist")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
cmake_path(SET LIFTSIM_SOURCE_DIR NORMALIZE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(LIFTSIM_FUZZ_DIR ${LIFTSIM_SOURCE_DIR}/fuzz)
include(${LIFTSIM_FUZZ_DIR}/targets.cmake)

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# rt_core's contact stage (FinalizeModel builds a trial collision world): Bullet, double precision.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

set(LIFTSIM_FUZZ_SANITIZERS address,undefined)
# Line tables are all the sanitizers' reports need (full -g costs a third more compile time).
add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,${LIFTSIM_FUZZ_SANITIZERS}
                    -fno-sanitize-recover=all)
add_link_options(-fsanitize=${LIFTSIM_FUZZ_SANITIZERS})

# Every source of io (its areas' files too), the MCAP reader, and scenarios with its hydro
# readers. Globbed: the areas gain files while they are being built up.
file(GLOB LIFTSIM_FUZZ_IO_SOURCES CONFIGURE_DEPENDS
     ${LIFTSIM_SOURCE_DIR}/io/src/*.cc ${LIFTSIM_SOURCE_DIR}/io/src/*/*.cc)
file(GLOB LIFTSIM_FUZZ_SCENARIO_SOURCES CONFIGURE_DEPENDS
     ${LIFTSIM_SOURCE_DIR}/scenarios/src/*.cc ${LIFTSIM_SOURCE_DIR}/scenarios/src/hydro/*.cc)

add_library(rt_core STATIC IMPORTED)
set_target_properties(rt_core PROPERTIES IMPORTED_LOCATION ${LIFTSIM_RT_CORE_LIBRARY})
target_include_directories(rt_core INTERFACE ${LIFTSIM_SOURCE_DIR}/rt_core/include)
target_link_libraries(rt_core INTERFACE Eigen3::Eigen Threads::Threads PkgConfig::BULLET)

add_library(fuzz_io STATIC ${LIFTSIM_FUZZ_IO_SOURCES})
target_include_directories(fuzz_io PUBLIC ${LIFTSIM_SOURCE_DIR}/io/include
                           PRIVATE ${LIFTSIM_SOURCE_DIR}/io/src)
target_link_libraries(fuzz_io PUBLIC rt_core)

add_library(fuzz_replay STATIC ${LIFTSIM_SOURCE_DIR}/replay/src/mcap_reader.cc
                               ${LIFTSIM_SOURCE_DIR}/replay/src/crc32.cc)
target_include_directories(fuzz_replay PUBLIC ${LIFTSIM_SOURCE_DIR}/replay/include
                           PRIVATE ${LIFTSIM_SOURCE_DIR}/replay/src)
target_link_libraries(fuzz_replay PRIVATE PkgConfig::ZSTD)

add_library(fuzz_scenarios STATIC ${LIFTSIM_FUZZ_SCENARIO_SOURCES})
target_include_directories(fuzz_scenarios PUBLIC ${LIFTSIM_SOURCE_DIR}/scenarios/include
                           PRIVATE ${LIFTSIM_SOURCE_DIR}/scenarios/src)
target_link_libraries(fuzz_scenarios PUBLIC rt_core PRIVATE yaml-cpp)

foreach(t ${LIFTSIM_FUZZ_TARGETS})
  add_executable(${t}_fuzz ${LIFTSIM_FUZZ_DIR}/${t}_fuzz.cc)
  target_include_directories(${t}_fuzz PRIVATE ${LIFTSIM_FUZZ_DIR})
  target_compile_definitions(${t}_fuzz PRIVATE
                             LIFTSIM_DBC_FILE="${LIFTSIM_SOURCE_DIR}/io/dbc/liftsim.dbc")
  target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
  if(t IN_LIST LIFTSIM_FUZZ_IO_TARGETS)
    target_link_libraries(${t}_fuzz PRIVATE fuzz_io)
  elseif(t IN_LIST LIFTSIM_FUZZ_REPLAY_TARGETS)
    target_link_libraries(${t}_fuzz PRIVATE fuzz_replay)
  else()
    target_link_libraries(${t}_fuzz PRIVATE fuzz_scenarios)
  endif()
endforeach()
