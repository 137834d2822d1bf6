cmake_minimum_required(VERSION 3.20)
project(codrive VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere, so the static libraries can be linked into a shared
# object (the Python module, python/).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(CODRIVE_BUILD_TESTS "Build the unit tests" ON)
option(CODRIVE_BUILD_BENCH "Build the benchmarks" ON)
option(CODRIVE_BUILD_FUZZ "Build the libFuzzer targets of the file readers (clang; scripts/fuzz.sh)" OFF)
option(CODRIVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test_sanitizers.sh)" OFF)
# Each target's sources compile in batches of eight, so the headers and the templates they share
# (Eigen, the model's jets, GoogleTest, CLI11) are parsed and generated once per batch, not once
# per file: a clean build takes about a third less time. An edit recompiles its whole batch;
# switch it off for a long edit-compile session. Names at file scope (anonymous namespaces,
# statics) must be unique within a target: two constants of one name fail to compile, but two
# helper functions of one name with different parameters would silently overload each other.
option(CODRIVE_UNITY_BUILD "Compile each target's sources in batches (faster clean builds)" ON)
if(CODRIVE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Sanitizer builds: every library and program instrumented, the first report fatal, and the
# standard library's own bounds checks on. The fuzz build adds libFuzzer's coverage hooks.
if(CODRIVE_SANITIZE OR CODRIVE_BUILD_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(CODRIVE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CODRIVE_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Project data shipped with the sources (default track, vehicle, tuning). An installed codrive
# reads its copy under share/codrive instead (cmake/codrive_package.cmake, docs/install.md).
add_compile_definitions(CODRIVE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The DDS layer (src/dds, docs/deployment.md): on where Cyclone DDS and ROS 2's msg2idl are
# installed (Debian: cyclonedds-dev cyclonedds-tools rosidl-tools python3-catkin-pkg python3-empy;
# scripts/install_deps.sh). Cyclone's generated types are C, so C is enabled with it. Off in the
# fuzz build, which builds the file readers' targets only.
find_package(CycloneDDS 0.10 CONFIG QUIET)
find_program(CODRIVE_MSG2IDL msg2idl.py PATHS /usr/libexec/rosidl)
set(codrive_dds_default OFF)
if(CycloneDDS_FOUND AND CODRIVE_MSG2IDL AND NOT CODRIVE_BUILD_FUZZ)
  set(codrive_dds_default ON)
endif()
option(CODRIVE_BUILD_DDS "Build the DDS layer (needs Cyclone DDS and ROS 2's rosidl tools)" ${codrive_dds_default})
if(CODRIVE_BUILD_DDS)
  if(NOT CycloneDDS_FOUND OR NOT CODRIVE_MSG2IDL)
    message(FATAL_ERROR "CODRIVE_BUILD_DDS needs Cyclone DDS 0.10 and msg2idl.py (Debian: cyclonedds-dev "
                        "cyclonedds-tools rosidl-tools python3-catkin-pkg python3-empy; scripts/install_deps.sh)")
  endif()
  enable_language(C)
else()
  message(STATUS "codrive: the DDS layer is not built (CODRIVE_BUILD_DDS=OFF; it needs Cyclone DDS and "
                 "ROS 2's rosidl tools: scripts/install_deps.sh)")
endif()

# Layers, dependencies pointing downwards; each exports its library (codrive_export_library).
include(cmake/codrive_package.cmake)
foreach(layer core track model solver planning control sim loop realtime dds deploy identify report study)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/CMakeLists.txt)
    add_subdirectory(src/${layer})
  endif()
endforeach()
add_subdirectory(apps/codrive)
add_subdirectory(apps/trackgen)
add_subdirectory(apps/settings_dict)
codrive_install_package()

if(CODRIVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# The Python module (python/, docs/python.md): on where Debian's pybind11-dev and python3-dev are
# installed, built for Debian's interpreter (not another python3 on PATH). Off in the sanitizer
# and fuzz builds: an instrumented module loads only into an instrumented interpreter.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(codrive_python_default OFF)
if(pybind11_FOUND AND NOT (CODRIVE_SANITIZE OR CODRIVE_BUILD_FUZZ))
  set(codrive_python_default ON)
endif()
option(CODRIVE_BUILD_PYTHON "Build the Python module codrive (needs pybind11-dev, python3-dev)" ${codrive_python_default})
if(CODRIVE_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "CODRIVE_BUILD_PYTHON needs pybind11 and the Python headers for ${Python3_EXECUTABLE} "
                        "(Debian: pybind11-dev python3-dev; scripts/install_deps.sh)")
  endif()
  add_subdirectory(python)
elseif(NOT pybind11_FOUND)
  message(STATUS "codrive: the Python module is not built: no pybind11 or Python headers for ${Python3_EXECUTABLE} "
                 "(Debian: pybind11-dev python3-dev; scripts/install_deps.sh)")
else()
  message(STATUS "codrive: the Python module is not built (CODRIVE_BUILD_PYTHON=OFF, the default of sanitizer and fuzz builds)")
endif()

if(CODRIVE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(CODRIVE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
