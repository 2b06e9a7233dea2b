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
option(DSDSA_PYTHON "Build the Python module dsdsa (pybind11) into build/python" ON)
# -march=native for the whole build (library, tools, tests): AVX2/FMA where the CPU has them.
# Off by default: results then differ from the portable build in the last digits (FMA).
option(DSDSA_NATIVE "Optimise for the building machine's CPU (-march=native)" OFF)
if(DSDSA_NATIVE)
  # GCC 12's -Wmaybe-uninitialized misfires inside Eigen's AVX-512 reductions (minCoeff in
  # analysis/chart.cpp), and -Warray-bounds on Eigen's AVX-512 stores into a Vector3d
  # (analysis/equilibria.cpp); both are kept in the portable build.
  add_compile_options(-march=native -Wno-maybe-uninitialized -Wno-array-bounds)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
# SUNDIALS 6.4 (Debian libsundials-dev): CVODE (BDF) and ARKODE (explicit 8th order).
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode arkode nvecserial sunmatrixdense
             sunlinsoldense)
# SLICOT (Debian libslicot-dev, Fortran 77): SB02OD solves the Riccati equation of the lqr
# control law (analysis/lqr.cpp, its own extern "C" prototype). The shared libslicot.so
# brings LAPACK, BLAS and the gfortran runtime as its own dependencies; LAPACK is named
# too, for a static libslicot.a.
find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
find_package(LAPACK REQUIRED)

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

# libcore: every .cpp below libcore/ (folders as in DESIGN.md), compiled once (position
# independent) into the static library dsdsa_core (what the tools and tests link) and the
# shared library dsdsa_core_shared (libdsdsa_core.so, installed for other programs).
file(GLOB_RECURSE DSDSA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/libcore/*.cpp)
add_library(dsdsa_core_objects OBJECT ${DSDSA_CORE_SOURCES})
set_target_properties(dsdsa_core_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(dsdsa_core_objects PRIVATE ${DSDSA_WARNINGS})
add_library(dsdsa_core STATIC $<TARGET_OBJECTS:dsdsa_core_objects>)
add_library(dsdsa_core_shared SHARED $<TARGET_OBJECTS:dsdsa_core_objects>)
set_target_properties(dsdsa_core_shared PROPERTIES OUTPUT_NAME dsdsa_core EXPORT_NAME core
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
set_target_properties(dsdsa_core PROPERTIES EXPORT_NAME core_static)
# Installed headers: <prefix>/include/dsdsa/{model,dynamics,...}/*.hpp and dsdsa/version.hpp;
# they include each other as "model/spacecraft.hpp", so include/dsdsa is on the path too.
foreach(t dsdsa_core_objects dsdsa_core dsdsa_core_shared)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/libcore> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/dsdsa>)
  target_link_libraries(${t} PUBLIC Eigen3::Eigen Boost::headers NLopt::nlopt tomlplusplus::tomlplusplus)
  # SUNDIALS (CVODE, ARKODE) behind dynamics::integrate; not in the public headers.
  target_link_libraries(${t} PRIVATE SUNDIALS::cvode_shared SUNDIALS::arkode_shared
                        SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
                        SUNDIALS::sunlinsoldense_shared)
  target_link_libraries(${t} PRIVATE ${SLICOT_LIBRARY} LAPACK::LAPACK)
endforeach()
# Boost 1.74's uBLAS (Odeint's Rosenbrock stepper) calls std::allocator::construct, removed
# in C++20: that one translation unit, with a uBLAS-free interface, is C++17.
set_source_files_properties(${CMAKE_SOURCE_DIR}/libcore/dynamics/stiff_stepper.cpp
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")

# Tools: tools/<name>.cpp -> executable <name>.
file(GLOB DSDSA_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.cpp)
set(DSDSA_TOOLS)
foreach(src ${DSDSA_TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  list(APPEND DSDSA_TOOLS ${tool})
  add_executable(${tool} ${src})
  target_compile_options(${tool} PRIVATE ${DSDSA_WARNINGS})
  target_link_libraries(${tool} PRIVATE dsdsa_core CLI11::CLI11)
endforeach()

# make install PREFIX=DIR: tools, libraries, headers, CMake package, pkg-config, man pages.
include(cmake/install.cmake)

if(DSDSA_PYTHON)
  add_subdirectory(python)
endif()

enable_testing()
add_subdirectory(tests)

if(DSDSA_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
