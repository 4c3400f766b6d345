#!/usr/bin/env bash
# Installs the Debian packages hisnet needs, and only those that are missing.
# Called by both README commands (make run, make test) and by .ci/run. With --test (make test)
# also what only the tests use: GNU Octave and its control package, which read hisnet's MAT-files
# in tests/octave/.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libginac-dev libcln-dev
  libeigen3-dev
  libnlopt-cxx-dev
  libgtest-dev libgmock-dev
  nlohmann-json3-dev libcli11-dev libfmt-dev
  libsundials-dev
  gnuplot-nox
  libopenmpi-dev openmpi-bin
  libmatio-dev
  pybind11-dev python3-dev python3-numpy
)
if [ "${1:-}" = "--test" ]; then
  packages+=(octave octave-control)
fi
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
