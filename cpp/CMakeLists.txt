# The instruction set (OVERTOP_ARCH, top-level CMakeLists.txt) resolved to a -march flag.
set(OVERTOP_ARCH_FLAG "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(NOT OVERTOP_ARCH MATCHES "^(auto|x86-64-v2|x86-64-v3|native)$")
    message(FATAL_ERROR "OVERTOP_ARCH = '${OVERTOP_ARCH}': expected auto, x86-64-v2, x86-64-v3 or native")
  endif()
  set(overtop_arch ${OVERTOP_ARCH})
  if(overtop_arch STREQUAL "auto")
    # x86-64-v3 only where a program built for it runs here (not when cross-compiling).
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
    check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"bmi2\") ? 0 : 1; }"
                          OVERTOP_HOST_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    if(OVERTOP_HOST_RUNS_X86_64_V3)
      set(overtop_arch x86-64-v3)
    else()
      set(overtop_arch x86-64-v2)
    endif()
  endif()
  set(OVERTOP_ARCH_FLAG -march=${overtop_arch})
  message(STATUS "overtop: engine compiled with ${OVERTOP_ARCH_FLAG} (OVERTOP_ARCH = ${OVERTOP_ARCH})")
endif()
set(OVERTOP_ARCH_RESOLVED "${OVERTOP_ARCH_FLAG}" CACHE INTERNAL "the engine's -march flag")

# Engine library: no Python in it.
file(GLOB_RECURSE OVERTOP_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/overtop/*.cpp)
# The engine's hash (common/build_id.hpp): over every source and header, in path order, and the
# instruction set they are compiled for; CMake re-runs (and only the generated file recompiles)
# when one of them changes.
file(GLOB_RECURSE OVERTOP_HASHED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/overtop/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/overtop/*.hpp)
list(SORT OVERTOP_HASHED_SOURCES)
set(OVERTOP_HASHES "")
foreach(source ${OVERTOP_HASHED_SOURCES})
  file(SHA256 ${source} source_hash)
  file(RELATIVE_PATH source_path ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(APPEND OVERTOP_HASHES "${source_path} ${source_hash}\n")
endforeach()
string(APPEND OVERTOP_HASHES "instruction set ${OVERTOP_ARCH_FLAG}\n")
string(SHA256 OVERTOP_ENGINE_HASH "${OVERTOP_HASHES}")
string(SUBSTRING ${OVERTOP_ENGINE_HASH} 0 16 OVERTOP_ENGINE_HASH)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OVERTOP_HASHED_SOURCES})
configure_file(build_id.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_id.cpp @ONLY)
add_library(overtop_engine STATIC ${OVERTOP_ENGINE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/build_id.cpp)
# Engine headers are included by room: "kernels/kernels.hpp", "case/case.hpp", ...
target_include_directories(overtop_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/overtop ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${HDF5_INCLUDE_DIRS})
target_link_libraries(overtop_engine PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
                                            ${HDF5_C_LIBRARIES})
target_compile_definitions(overtop_engine PUBLIC OVERTOP_VERSION="${PROJECT_VERSION}" ${HDF5_DEFINITIONS})
target_compile_options(overtop_engine PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion)
# Let GCC if-convert and vectorise the pair loop (docs/performance.md): without these two it keeps
# the loop scalar ("control flow in loop"), as a selected sqrt or division might set errno or
# raise a floating-point trap. Neither changes a value: the engine reads no errno of a math
# function and enables no floating-point traps. (Not -ffast-math: no reassociation, NaN and
# infinity keep their IEEE meaning, which the run's checks for a blown-up state rely on.)
target_compile_options(overtop_engine PRIVATE -fno-math-errno -fno-trapping-math)
if(OVERTOP_ARCH_FLAG)
  target_compile_options(overtop_engine PUBLIC ${OVERTOP_ARCH_FLAG})
endif()
if(OVERTOP_SANITIZE)
  target_compile_options(overtop_engine PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(overtop_engine PUBLIC -fsanitize=address,undefined)
endif()

# Compiled command-line program.
add_executable(overtop-run cli/overtop_run.cpp)
target_link_libraries(overtop-run PRIVATE overtop_engine)
target_compile_options(overtop-run PRIVATE -Wall -Wextra)

# Python binding (only when built by scikit-build-core or asked for).
if(SKBUILD)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB OVERTOP_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
  pybind11_add_module(_core MODULE ${OVERTOP_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE overtop_engine)
  install(TARGETS _core DESTINATION overtop)
  install(TARGETS overtop-run DESTINATION ${SKBUILD_SCRIPTS_DIR})
endif()

if(OVERTOP_BUILD_TESTS)
  file(GLOB OVERTOP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.cpp)
  add_executable(overtop_tests tests/main.cpp ${OVERTOP_TEST_SOURCES})
  target_link_libraries(overtop_tests PRIVATE overtop_engine)
  target_include_directories(overtop_tests PRIVATE /usr/include/doctest)
  add_test(NAME engine_unit_tests COMMAND overtop_tests)
endif()
