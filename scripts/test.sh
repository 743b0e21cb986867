#!/usr/bin/env bash
# Sets up overtop, then runs the C++ unit tests (ctest) and the Python test suite (pytest).
# Fast by default; the long validation runs are marked `slow`: run them with
#   python3 -m pytest -m slow
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

cmake -S . -B build/tests -G Ninja -DOVERTOP_BUILD_TESTS=ON -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/tests --target overtop_tests
ctest --test-dir build/tests --output-on-failure --no-tests=error

ruff check python tests benchmarks
python3 -m pytest -m "not slow" "$@"
