include(GoogleTest)
# One test executable per folder of tests/ (mirroring libcore/), e.g. test_modes. Shared
# fixtures live in tests/support/ and are included from the tests/ root as
# "support/fixtures.hpp", the way libcore's headers are included from libcore/.
set(DSDSA_TEST_SUITES modes model dynamics analysis io run tools)
# Per-test timeout [s]: the sanitizers' instrumentation runs the long integrations ~40x slower.
if(DSDSA_SANITIZE)
  set(DSDSA_TEST_TIMEOUT 3600)
else()
  set(DSDSA_TEST_TIMEOUT 600)
endif()
foreach(suite ${DSDSA_TEST_SUITES})
  file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(suite_sources)
    add_executable(test_${suite} ${suite_sources})
    target_compile_options(test_${suite} PRIVATE ${DSDSA_WARNINGS})
    target_link_libraries(test_${suite} PRIVATE dsdsa_core GTest::gtest_main)
    target_include_directories(test_${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${suite} PRIVATE
      DSDSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DSDSA_BINARY_DIR="${CMAKE_BINARY_DIR}")
    if(DSDSA_SANITIZE)  # tool_helpers.hpp: no address-space limit (the sanitizers reserve more)
      target_compile_definitions(test_${suite} PRIVATE DSDSA_SANITIZED=1)
    endif()
    gtest_discover_tests(test_${suite} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${DSDSA_TEST_TIMEOUT})
  endif()
endforeach()

# The installed tree, used from outside: find_package(dsdsa) and pkg-config consumers.
add_test(NAME Install.ConsumerProjects
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(Install.ConsumerProjects PROPERTIES TIMEOUT ${DSDSA_TEST_TIMEOUT})
if(DSDSA_SANITIZE)  # the installed library is sanitized: its consumers link the runtime
  set_property(TEST Install.ConsumerProjects PROPERTY
               ENVIRONMENT DSDSA_CONSUMER_FLAGS=-fsanitize=address,undefined)
endif()

# The Python module against the tools (Debian's python3 with numpy).
if(DSDSA_PYTHON)
  add_test(NAME Python.Module
           COMMAND ${DSDSA_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py
                   ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(Python.Module PROPERTIES TIMEOUT ${DSDSA_TEST_TIMEOUT}
                       ENVIRONMENT PYTHONPATH=${CMAKE_BINARY_DIR}/python)
  if(DSDSA_SANITIZE)
    # The interpreter is not instrumented: the ASan runtime must come first (LD_PRELOAD),
    # with libstdc++ (else ASan's __cxa_throw interceptor finds no real one: "CHECK failed:
    # asan_interceptors.cpp:320" at the first C++ throw), and CPython's own allocations
    # alive at exit are not the module's leaks.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE DSDSA_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE DSDSA_LIBSTDCXX OUTPUT_STRIP_TRAILING_WHITESPACE)
    set_property(TEST Python.Module APPEND PROPERTY ENVIRONMENT
                 "LD_PRELOAD=${DSDSA_LIBASAN}:${DSDSA_LIBSTDCXX}" ASAN_OPTIONS=detect_leaks=0)
  endif()
endif()

# The fidelity statements (scripts/fidelity-statements.tsv) and the verdict rules.
find_program(DSDSA_PYTHON3 python3)
if(DSDSA_PYTHON3)
  add_test(NAME Scripts.FidelityStatements
           COMMAND ${DSDSA_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/test_fidelity.py
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
