include(GoogleTest)
# One test executable per folder of tests/ (mirroring libcore/), e.g. test_modes.
set(DSDSA_TEST_SUITES modes model dynamics analysis io tools)
foreach(suite ${DSDSA_TEST_SUITES})
  file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(suite_sources)
    add_executable(test_${suite} ${suite_sources})
    target_compile_options(test_${suite} PRIVATE ${DSDSA_WARNINGS})
    target_link_libraries(test_${suite} PRIVATE dsdsa_core GTest::gtest_main)
    target_compile_definitions(test_${suite} PRIVATE
      DSDSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DSDSA_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(test_${suite} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
