cmake_minimum_required(VERSION 3.20)
project(hopbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOPBENCH_TESTS "Build the Catch2 tests" ON)
option(HOPBENCH_BENCH "Build the Google Benchmark benchmarks" ON)
option(HOPBENCH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(HOPBENCH_FUZZ "Build the libFuzzer targets (clang; driven by tests/fuzz/run_smoke.sh)" OFF)

# ccache when present: CGAL translation units are expensive to rebuild
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# --- dependencies (Debian 12 packages; see README) -----------------------------
# each failure names the Debian package that provides the missing piece
macro(hopbench_require found pkg what)
  if(NOT ${found})
    message(FATAL_ERROR "hopbench: ${what} not found: install the Debian package '${pkg}' "
                        "(scripts/demo and scripts/test install everything that is missing)")
  endif()
endmacro()

find_package(PkgConfig)
hopbench_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
pkg_check_modules(ODE IMPORTED_TARGET ode)
hopbench_require(ODE_FOUND libode-dev "ODE (Open Dynamics Engine)")
find_package(CGAL QUIET)
hopbench_require(CGAL_FOUND libcgal-dev "CGAL")
find_package(Eigen3 QUIET NO_MODULE)
hopbench_require(Eigen3_FOUND libeigen3-dev "Eigen3")
find_package(OpenMP QUIET)
hopbench_require(OpenMP_CXX_FOUND "libgomp1 (part of g++)" "OpenMP")
find_package(tomlplusplus QUIET)
hopbench_require(tomlplusplus_FOUND libtomlplusplus-dev "toml++")
find_package(CLI11 QUIET)
hopbench_require(CLI11_FOUND libcli11-dev "CLI11")
find_package(nlohmann_json QUIET)
hopbench_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann-json")
pkg_check_modules(NLOPT IMPORTED_TARGET nlopt)
hopbench_require(NLOPT_FOUND libnlopt-cxx-dev "NLopt (the tuner's optimisers)")

# --- warnings and flags, in one INTERFACE target -------------------------------
add_library(hopbench_warnings INTERFACE)
target_compile_options(hopbench_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)
# no fused multiply-add contraction: results must not depend on how the compiler schedules arithmetic
add_compile_options(-ffp-contract=off)
if(HOPBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# the layers (docs/architecture.md): cmake/layers.cmake checks every include against its table and
# gives each target the include roots of the layers it may see (hopbench_layer_view)
include(cmake/layers.cmake)
add_library(hoputil src/util/hash.cpp src/util/files.cpp)
hopbench_layer_view(hoputil util)
target_link_libraries(hoputil PRIVATE hopbench_warnings)
add_subdirectory(terrain)
add_subdirectory(eval)
add_subdirectory(src)
if(HOPBENCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(cmake/install.cmake)  # install rules, man page, bash completion, Debian package (cpack -G DEB)

if(HOPBENCH_TESTS)
  find_package(Catch2 QUIET)
  hopbench_require(Catch2_FOUND catch2 "Catch2")
  enable_testing()
  add_subdirectory(tests)
endif()
