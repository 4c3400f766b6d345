% Baseline for `hisnet bench`: the same cost evaluation with GNU Octave's lsim (control package).
%   build/bin/hisnet bench --export-model /tmp/hisnet_model.json
%   octave --no-gui --quiet --eval "pkg load control; run('bench/lsim_baseline.m')"
% Needs Debian's octave and octave-control. Reads /tmp/hisnet_model.json (override with the
% environment variable HISNET_MODEL).
path = getenv('HISNET_MODEL');
if isempty(path), path = '/tmp/hisnet_model.json'; end
m = jsondecode(fileread(path));
iz = find(strcmp(m.inputs, 'z_rR')); im = find(strcmp(m.inputs, 'M_x'));
of = find(strcmp(m.outputs, 'F_R')); ot = find(strcmp(m.outputs, 'theta'));
sb = ss(m.A, m.B(:, iz), m.C(of, :), m.D(of, iz));
sr = ss(m.A, m.B(:, im), m.C(ot, :), m.D(ot, im));
times = zeros(1, 5);
for k = 1:5
  tic;
  yb = lsim(sb, m.bump.z_rR, m.bump.t);
  yf = lsim(sr, m.fishhook.M_x, m.fishhook.t);
  times(k) = toc;
end
printf('{"tool": "octave lsim", "cost_evaluation_ms": %.3f, "J": %.6g, "peak_roll_deg": %.6g}\n', ...
       1e3 * median(times), max(abs(yb)), max(abs(yf)) * 180 / pi);
