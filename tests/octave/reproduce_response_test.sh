#!/usr/bin/env bash
# `hisnet simulate --mat` read by GNU Octave (issue 18): examples/octave/reproduce_response.m
# rebuilds the bump and fishhook responses from the MAT-file by an independent exact method
# (Van Loan's matrix exponential of the cubic hold) and must agree with hisnet: at the samples to
# 1e-9 of the peak for the bump, and the bump's peaks and the fishhook's roll peak within 1e-6.
# Usage: reproduce_response_test.sh HISNET SOURCE_DIR [OCTAVE]
set -euo pipefail
hisnet=$1
src=$2
octave=${3:-octave}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
net=(--network N17 --set R=1e8,I=1e6,C=1e-11)
"$hisnet" simulate "${net[@]}" --scenario bump --mat "$dir/bump.mat" > /dev/null
"$hisnet" simulate "${net[@]}" --scenario fishhook --mat "$dir/fishhook.mat" > /dev/null
"$octave" --no-gui --quiet --no-window-system --eval "
  addpath('$src/examples/octave');
  [s, p] = reproduce_response('$dir/bump.mat', 128);
  if !(s < 1e-9 && p < 1e-6), disp('bump: not reproduced'); exit(1); end
  [s, p] = reproduce_response('$dir/fishhook.mat', 32, {'theta'});
  if !(p < 1e-6), disp('fishhook roll: not reproduced'); exit(1); end
  exit(0);"
