cmake_minimum_required(VERSION 3.20)
project(overtop VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OVERTOP_BUILD_TESTS "Build the C++ unit tests (ctest)" OFF)
# The x86-64 instruction set the engine is compiled for (docs/performance.md, session 16):
# x86-64-v3 (AVX2 and FMA: about 15 % faster on the wave flume), x86-64-v2 (SSE4.2, any x86-64 CPU
# of the last 15 years), native (this CPU), or auto: x86-64-v3 if the building machine runs it,
# else x86-64-v2. Results differ between levels at the rounding level, so the level is part of the
# engine's hash (common/build_id.hpp). Ignored on other processors.
set(OVERTOP_ARCH "auto" CACHE STRING "x86-64 instruction set: auto, x86-64-v2, x86-64-v3 or native")
set_property(CACHE OVERTOP_ARCH PROPERTY STRINGS auto x86-64-v2 x86-64-v3 native)
option(OVERTOP_SANITIZE "Build with AddressSanitizer and UBSan (debug builds)" OFF)

# System libraries (Debian: libeigen3-dev, libhdf5-dev, libtomlplusplus-dev).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

if(OVERTOP_BUILD_TESTS)
  enable_testing()  # here, so that ctest finds the tests from the top of the build tree
endif()

add_subdirectory(cpp)
