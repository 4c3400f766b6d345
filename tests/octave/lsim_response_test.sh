#!/usr/bin/env bash
# `hisnet simulate --mat` read by GNU Octave's control package (issue 18):
# examples/octave/lsim_response.m rebuilds ss(A, B, C, D) and runs lsim (first-order hold) on the
# file's inputs; at a fine step its peaks must agree with hisnet's to 1e-4 (lsim's hold is one
# order lower than hisnet's cubic: the difference is O((w h)^2), measured 4e-6..2e-5).
# Exit 77 (ctest: skipped) when octave has no control package.
# Usage: lsim_response_test.sh HISNET SOURCE_DIR [OCTAVE]
set -euo pipefail
hisnet=$1
src=$2
octave=${3:-octave}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
net=(--network N17 --set R=1e8,I=1e6,C=1e-11)
"$hisnet" simulate "${net[@]}" --scenario bump --step 1e-4 --mat "$dir/bump.mat" > /dev/null
"$hisnet" simulate "${net[@]}" --scenario fishhook --step 1e-3 --mat "$dir/fishhook.mat" > /dev/null
"$octave" --no-gui --quiet --no-window-system --eval "
  try
    pkg load control;
  catch
    disp('the control package is missing: apt-get install octave-control (make test installs it)');
    exit(77);
  end
  addpath('$src/examples/octave');
  [a, b, d1] = lsim_response('$dir/bump.mat', 'F_R');
  [a, b, d2] = lsim_response('$dir/bump.mat', 'F_L');
  [a, b, d3] = lsim_response('$dir/fishhook.mat', 'theta');
  d = [d1, d2, d3];
  if !all(isfinite(d) & d < 1e-4), disp('lsim does not reproduce the peaks'); exit(1); end
  exit(0);"
