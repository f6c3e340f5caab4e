# The SocketCAN VM test (label qemu) and the HIL feedback command-line test (label integration):
# docs/can.md, "The SocketCAN VM test".
add_library(liftsim_feedback_check STATIC feedback_check.cc feedback_expectations.cc)
target_include_directories(liftsim_feedback_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liftsim_feedback_check PUBLIC liftsim::io nlohmann_json::nlohmann_json
                      GTest::gtest)

set(LIFTSIM_QEMU_DEFINITIONS
  LIFTSIM_BINARY="$<TARGET_FILE:liftsim>"
  LIFTSIM_DBC_FILE="${LIFTSIM_IO_DBC_FILE}"
  LIFTSIM_QEMU_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  # The VM's work tree: the cached kernel package (cache/), the initramfs, the serial log.
  LIFTSIM_QEMU_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/vm")

liftsim_add_test(NAME qemu_can_feedback_cli_test SOURCES can_feedback_cli_test.cc
                 LIBS liftsim_feedback_check liftsim_test_support liftsim::io
                 LABELS integration TIMEOUT 300)
target_compile_definitions(qemu_can_feedback_cli_test PRIVATE ${LIFTSIM_QEMU_DEFINITIONS})
add_dependencies(qemu_can_feedback_cli_test liftsim)

# One ctest test for the whole program: the VM boots once (SetUpTestSuite) for all its checks.
# RUN_SERIAL: the emulated guest must keep real time, so nothing else runs beside it.
add_executable(qemu_socketcan_vm_test socketcan_vm_test.cc)
target_link_libraries(qemu_socketcan_vm_test PRIVATE liftsim_feedback_check liftsim_test_support
                      liftsim::io GTest::gtest GTest::gtest_main)
target_compile_definitions(qemu_socketcan_vm_test PRIVATE ${LIFTSIM_QEMU_DEFINITIONS})
add_dependencies(qemu_socketcan_vm_test liftsim)
add_test(NAME qemu_socketcan_vm_test COMMAND qemu_socketcan_vm_test)
set_tests_properties(qemu_socketcan_vm_test PROPERTIES LABELS qemu TIMEOUT 900 RUN_SERIAL TRUE)
