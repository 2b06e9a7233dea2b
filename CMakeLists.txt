cmake_minimum_required(VERSION 3.22)
project(dsdsa VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DSDSA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DSDSA_BENCH "Build the benchmarks" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
# SUNDIALS 6.4 (Debian libsundials-dev): CVODE (BDF) and ARKODE (explicit 8th order).
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode arkode nvecserial sunmatrixdense
             sunlinsoldense)

# Warnings on everywhere, errors in project code.
# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329).
set(DSDSA_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wno-restrict)
if(DSDSA_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires on std::regex / std::function internals under
  # the sanitizers' instrumentation; it is kept in the normal build.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(libcore/version.hpp.in ${CMAKE_BINARY_DIR}/generated/dsdsa/version.hpp @ONLY)

# libcore: every .cpp below libcore/ (folders as in DESIGN.md).
file(GLOB_RECURSE DSDSA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/libcore/*.cpp)
add_library(dsdsa_core STATIC ${DSDSA_CORE_SOURCES})
target_include_directories(dsdsa_core PUBLIC ${CMAKE_SOURCE_DIR}/libcore ${CMAKE_BINARY_DIR}/generated)
target_compile_options(dsdsa_core PRIVATE ${DSDSA_WARNINGS})
target_link_libraries(dsdsa_core PUBLIC Eigen3::Eigen Boost::headers NLopt::nlopt tomlplusplus::tomlplusplus)
target_link_libraries(dsdsa_core PRIVATE SUNDIALS::cvode_shared SUNDIALS::arkode_shared
                      SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
                      SUNDIALS::sunlinsoldense_shared)
# Boost 1.74's uBLAS (Odeint's Rosenbrock stepper) calls std::allocator::construct, removed
# in C++20: that one translation unit, with a uBLAS-free interface, is C++17.
set_source_files_properties(${CMAKE_SOURCE_DIR}/libcore/dynamics/stiff_stepper.cpp
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")

# Tools: tools/<name>.cpp -> executable <name>.
file(GLOB DSDSA_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.cpp)
foreach(src ${DSDSA_TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_compile_options(${tool} PRIVATE ${DSDSA_WARNINGS})
  target_link_libraries(${tool} PRIVATE dsdsa_core CLI11::CLI11)
endforeach()

enable_testing()
add_subdirectory(tests)

if(DSDSA_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
