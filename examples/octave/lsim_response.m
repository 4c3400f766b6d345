% lsim_response: hisnet's time response rebuilt with the control package's lsim, from the
% MAT-file of `hisnet simulate ... --mat FILE` (GNU Octave with octave-control, or MATLAB with
% the Control System Toolbox).
%
%   hisnet simulate --network N17 --set R=1e8,I=1e6,C=1e-11 --scenario bump --step 1e-4 --mat bump.mat
%   octave --no-gui --quiet --eval "pkg load control; lsim_response('bump.mat', 'F_R')"
%
% ss(A, B, C, D) is the model without its derivative feedthrough; hisnet's outputs are
% y = C x + D u + D1 u', so the D1 u' term is added to lsim's output. lsim holds the input
% piecewise linearly ('foh') where hisnet holds it by a cubic (docs/MODEL.md §5): the two agree
% to O((w h)^2), about 1e-5 of the peak at h = 0.1 ms and 1e-3 at hisnet's default 2 ms. For an
% exact rebuild at any step see reproduce_response.m.
% Returns lsim's peak |y| of output `name`, hisnet's and their relative difference.
function [peak_lsim, peak_hisnet, relative] = lsim_response(file, name)
  m = load(file);
  k = find(strcmp(m.output_names, name));
  if isempty(k)
    error('lsim_response: %s has no output %s', file, name);
  end
  sys = ss(m.A, m.B, m.C, m.D, 'stname', m.state_names, 'inname', m.input_names, ...
           'outname', m.output_names);
  t = m.t(:);
  x0 = zeros(size(m.A, 1), 1);
  if exist('OCTAVE_VERSION', 'builtin')
    y = lsim(sys, m.u, t, x0);  % octave-control's lsim holds the input by 'foh'
  else
    y = lsim(sys, m.u, t, x0, 'foh');
  end
  y = y + m.du * m.D1.';
  peak_lsim = max(abs(y(:, k)));
  peak_hisnet = m.peak(k);
  relative = abs(peak_lsim - peak_hisnet) / peak_hisnet;
  printf('%s of %s: lsim (foh, h = %g s) peak %.9g, hisnet %.9g, relative difference %.2e\n', ...
         name, m.network, m.step, peak_lsim, peak_hisnet, relative);
end
