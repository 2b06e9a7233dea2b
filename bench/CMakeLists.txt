# bench_*.cpp: Google Benchmark executables; rhs_callgrind: instruction counts per RHS
# under valgrind callgrind (bench/rhs_callgrind.sh, make bench-callgrind).
file(GLOB DSDSA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${DSDSA_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dsdsa_core benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE DSDSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
add_executable(rhs_callgrind rhs_callgrind.cpp)
target_compile_options(rhs_callgrind PRIVATE ${DSDSA_WARNINGS})
target_link_libraries(rhs_callgrind PRIVATE dsdsa_core)
target_compile_definitions(rhs_callgrind PRIVATE DSDSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
