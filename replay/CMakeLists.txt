# liftsim::replay: session recording and replay. MCAP writer/reader/info now; the recorder,
# playback, re-simulation and debrief report join this target later.
add_library(liftsim_replay
  src/crc32.cc
  src/mcap_info.cc
  src/mcap_reader.cc
  src/mcap_writer.cc
  src/session_recorder.cc
  # --- recorder, playback, resim, debrief sources go here ---
)
add_library(liftsim::replay ALIAS liftsim_replay)
target_include_directories(liftsim_replay
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(liftsim_replay PUBLIC cxx_std_20)
target_link_libraries(liftsim_replay
  PUBLIC nlohmann_json::nlohmann_json liftsim::io liftsim::hmi_bridge liftsim::scenarios
  PRIVATE PkgConfig::ZSTD Threads::Threads)

if(LIFTSIM_BUILD_TESTS)
  liftsim_add_test(NAME replay_crc32_test SOURCES test/crc32_test.cc LIBS liftsim::replay)
  liftsim_add_test(NAME replay_mcap_writer_test
    SOURCES test/mcap_writer_test.cc test/mcap_test_util.cc LIBS liftsim::replay PkgConfig::ZSTD
    Threads::Threads)
  liftsim_add_test(NAME replay_mcap_reader_test
    SOURCES test/mcap_reader_test.cc test/mcap_test_util.cc LIBS liftsim::replay)
  liftsim_add_test(NAME replay_mcap_info_test
    SOURCES test/mcap_info_test.cc test/mcap_test_util.cc LIBS liftsim::replay)

  # Interoperability with Foxglove's TypeScript reader (@mcap/core). Needs node and
  # `npm ci --prefix tests/interop/mcap_js` (scripts/setup); fails, not skips, without them.
  cmake_path(SET LIFTSIM_MCAP_JS_DIR NORMALIZE "${CMAKE_CURRENT_SOURCE_DIR}/../tests/interop/mcap_js")
  find_program(LIFTSIM_NODE_EXECUTABLE node)
  liftsim_add_test(NAME replay_mcap_interop_test
    SOURCES test/mcap_interop_test.cc test/mcap_test_util.cc LIBS liftsim::replay
    LABELS interop)
  target_compile_definitions(replay_mcap_interop_test PRIVATE
    LIFTSIM_MCAP_JS_DIR="${LIFTSIM_MCAP_JS_DIR}"
    LIFTSIM_NODE_EXECUTABLE="${LIFTSIM_NODE_EXECUTABLE}")
endif()

if(LIFTSIM_BUILD_TESTS)
  liftsim_add_test(NAME replay_session_recorder_test SOURCES test/session_recorder_test.cc
                   LIBS liftsim::replay LABELS unit)
endif()
