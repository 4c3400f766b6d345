#!/usr/bin/env bash
# Installs the build into a temporary prefix and imports the module from there with nothing
# but the prefix's dist-packages on PYTHONPATH (no build tree, no source tree).
# Usage: install_test.sh CMAKE BUILD_DIR MODULE_DIR_UNDER_PREFIX PYTHON3
set -euo pipefail
cmake=$1 build=$2 module_dir=$3 python=$4
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
"$cmake" --install "$build" --prefix "$prefix" >/dev/null
cd "$prefix"
PYTHONPATH="$prefix/$module_dir" "$python" - "$prefix" <<'PY'
import sys
import hisnet
prefix = sys.argv[1]
assert hisnet.__file__.startswith(prefix), hisnet.__file__
m = hisnet.Model("N17", values={"R": 1e8, "I": 1e5, "C": 2e-10})
assert m.ss()["stable"]
assert abs(m.tf(9.42j)) > 0
print("imported", hisnet.__file__)
PY
