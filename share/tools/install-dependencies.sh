#!/usr/bin/env bash
# Installs the Debian 12 packages Tsuchi needs, if any is missing. Safe to run again.
# --tests (README command 2) adds what only the tests use: ParaView (pvpython), xvfb and meshio,
# to open the output with real readers (tests/test_readers.sh), and jsonschema, to check the
# scenarios against `tsuchi schema --json-schema` (tests/schema/check_json_schema.py).
set -euo pipefail
# clang, libomp-14-dev and libclang-rt-14-dev: the sanitizer and fuzzer build of command 2.
packages=(cmake make g++ gfortran pkg-config libeigen3-dev libyaml-cpp-dev libspdlog-dev libhdf5-dev
          libgtest-dev libcli11-dev python3 python3-matplotlib python3-numpy python3-h5py python3-yaml
          clang libomp-14-dev libclang-rt-14-dev)
if [ "${1:-}" = "--tests" ]; then
  packages+=(paraview python3-paraview xvfb xauth python3-meshio python3-jsonschema)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "install-dependencies: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  SUDO=""
elif command -v sudo >/dev/null 2>&1; then
  SUDO="sudo"
else
  echo "install-dependencies: not root and no sudo; run as root: apt-get install -y ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
