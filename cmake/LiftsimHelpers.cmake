# liftsim_add_test(NAME name SOURCES a.cc ... LIBS lib ... [LABELS l ...])
# One gtest executable per source file under test, registered with ctest through gtest_discover_tests.
function(liftsim_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set(props TIMEOUT ${T_TIMEOUT})
  if(T_LABELS)
    # Several labels form one property value: keep their separators through the argument list.
    string(REPLACE ";" "\\;" labels "${T_LABELS}")
    list(APPEND props LABELS "${labels}")
  endif()
  gtest_discover_tests(${T_NAME} TEST_PREFIX "${T_NAME}." PROPERTIES ${props}
                       DISCOVERY_TIMEOUT 30)
endfunction()
