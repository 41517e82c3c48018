cmake_minimum_required(VERSION 3.18)
project(neubot LANGUAGES CXX)

# Two ways in: scikit-build-core builds the Python extension (NEUBOT_PYTHON=ON),
# NEUBOT_TESTS=ON adds the GoogleTest suite (scripts/test.sh: in the extension's build; alone, with
# NEUBOT_PYTHON off, for the sanitizers).
option(NEUBOT_PYTHON "Build the Python extension neubot._core" OFF)
option(NEUBOT_TESTS "Build the GoogleTest suite" OFF)
# AddressSanitizer and UndefinedBehaviorSanitizer over neubot's own code (ODE and GoogleTest come from
# Debian uninstrumented); any report fails the test that caused it. See docs/architecture.md.
option(NEUBOT_SANITIZE "Build with -fsanitize=address,undefined" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# System libraries come from Debian. Each failure names the package that provides what is missing.
find_package(PkgConfig)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "pkg-config not found: install it with 'apt-get install pkg-config'")
endif()
# Debian ships no CMake config for ODE, only ode.pc.
pkg_check_modules(ODE IMPORTED_TARGET ode)
if(NOT ODE_FOUND)
  message(FATAL_ERROR "ODE (Open Dynamics Engine) not found: install it with 'apt-get install libode-dev'")
endif()
pkg_get_variable(ODE_PRECISION ode precision)
if(NOT ODE_PRECISION STREQUAL "dDOUBLE")
  message(FATAL_ERROR "neubot needs ODE built in double precision (ode.pc says '${ODE_PRECISION}')")
endif()
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen 3 not found: install it with 'apt-get install libeigen3-dev'")
endif()
find_package(GSL QUIET)
if(NOT GSL_FOUND)
  message(FATAL_ERROR "GSL not found: install it with 'apt-get install libgsl-dev'")
endif()

if(NEUBOT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(cpp/neubot)

if(NEUBOT_PYTHON)
  find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(cpp/bindings)
endif()

if(NEUBOT_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "GoogleTest not found: install it with 'apt-get install libgtest-dev'")
  endif()
  enable_testing()
  add_subdirectory(cpp/tests)
endif()
