// What identifies the engine a result came from, beyond its release number.
#pragma once

namespace overtop {

/// SHA-256 (first 16 hex digits) of the engine's sources (cpp/overtop/**) as they were built and
/// of the instruction set they were compiled for (OVERTOP_ARCH: its levels round differently):
/// two builds with the same release number but different physics or rounding give different
/// ids, so a stored result can tell whether it is still current. Generated at configure time
/// (cpp/build_id.cpp.in), which CMake re-runs whenever an engine source changes.
const char* engine_source_hash();

}  // namespace overtop
