#!/usr/bin/env bash
# Sets up overtop on a fresh Debian/Ubuntu machine: the system libraries (Eigen, HDF5, toml++,
# doctest) from the distribution, then the Python package (engine, overtop-run, overtop) with pip.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ libeigen3-dev libhdf5-dev libtomlplusplus-dev doctest-dev pkg-config)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" = 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

python3 -m pip install -q --upgrade pip >/dev/null 2>&1 || true
python3 -m pip install -q ".[test]"
echo "setup: overtop $(python3 -c 'import overtop; print(overtop.__version__)') installed;" \
     "overtop-run is $(command -v overtop-run)" >&2
