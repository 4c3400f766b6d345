% reproduce_response: rebuilds hisnet's time response in GNU Octave or MATLAB from the MAT-file of
% `hisnet simulate ... --mat FILE` and compares it with hisnet's own.
%
%   octave --no-gui --quiet --eval "reproduce_response('run.mat')"
%   [sample, peak] = reproduce_response('run.mat', 128, {'theta'})   % finer; theta only
%
% The file holds the state space (A, B, C, D, D1: y = C x + D u + D1 u') and the inputs at the
% samples: u, and their rates from the right (du) and from the left (du_left; they differ at a
% kink). hisnet holds the input over each step by the cubic through u and those two rates
% (docs/MODEL.md §5). Here that cubic is propagated exactly by an independent method: the
% augmented system z = [x; u; u'; u''; u'''] is linear and autonomous over a step, so
% z(t + h/r) = expm(M h / r) z(t) (Van Loan's block matrix). The output is evaluated at r points
% per step, which also gives the peak between samples. (A step with a kink strictly inside it
% is held by hisnet with the input's mean instead; this rebuild does not, so such steps differ.)
% Prints, per output, the largest deviation at the samples relative to the output's peak and
% both peaks; returns the largest of each over the outputs compared: those named in `names`
% (default: all), less any whose peak is at roundoff level (below 1e-9 in SI units, e.g. the heave
% of a symmetric manoeuvre).
function [worst_sample, worst_peak] = reproduce_response(file, r, names)
  if nargin < 2
    r = 16;
  end
  if nargin < 3
    names = {};
  end
  m = load(file);
  h = m.step;
  [n_samples, n_in] = size(m.u);
  n = size(m.A, 1);
  I = eye(n_in);
  Z = zeros(n_in);
  % z = [x; p0; p1; p2; p3] with u = p0, p0' = p1, p1' = p2, p2' = p3, p3' = 0.
  M = [m.A, m.B, zeros(n, 3 * n_in);
       zeros(n_in, n), Z, I, Z, Z;
       zeros(n_in, n), Z, Z, I, Z;
       zeros(n_in, n), Z, Z, Z, I;
       zeros(n_in, n + 4 * n_in)];
  E = expm(M * (h / r));
  out = @(z) m.C * z(1:n) + m.D * z(n + 1:n + n_in) + m.D1 * z(n + n_in + 1:n + 2 * n_in);
  n_out = size(m.C, 1);
  y = zeros(n_samples, n_out);
  peak = zeros(n_out, 1);
  x = zeros(n, 1);
  y(1, :) = (m.C * x + m.D * m.u(1, :)' + m.D1 * m.du(1, :)')';
  peak = max(peak, abs(y(1, :)'));
  for k = 1:n_samples - 1
    u0 = m.u(k, :)';  u1 = m.u(k + 1, :)';  v0 = m.du(k, :)';  v1 = m.du_left(k + 1, :)';
    % The cubic u(tau) = u0 + v0 tau + c2 tau^2 + c3 tau^3 with u(h) = u1, u'(h) = v1.
    c2 = (3 * (u1 - u0) / h - 2 * v0 - v1) / h;
    c3 = (2 * (u0 - u1) / h + v0 + v1) / h^2;
    z = [x; u0; v0; 2 * c2; 6 * c3];
    for j = 1:r
      z = E * z;
      peak = max(peak, abs(out(z)));
    end
    x = z(1:n);
    % At the sample the output takes the input's rate from the right (a jump of D1 u' at a kink).
    y(k + 1, :) = (m.C * x + m.D * m.u(k + 1, :)' + m.D1 * m.du(k + 1, :)')';
    peak = max(peak, abs(y(k + 1, :)'));
  end
  worst_sample = 0;
  worst_peak = 0;
  fprintf('%-10s %16s %16s %12s %12s\n', 'output', 'peak (hisnet)', 'peak (here)', ...
         'rel. sample', 'rel. peak');
  for j = 1:n_out
    scale = max(abs(m.y(:, j)));
    if scale < 1e-9 || (~isempty(names) && ~any(strcmp(names, strtrim(m.output_names{j}))))
      continue;
    end
    dev = max(abs(y(:, j) - m.y(:, j))) / scale;
    dpeak = abs(peak(j) - m.peak(j)) / m.peak(j);
    fprintf('%-10s %16.10g %16.10g %12.3g %12.3g\n', m.output_names{j}, m.peak(j), peak(j), dev, ...
           dpeak);
    worst_sample = max(worst_sample, dev);
    worst_peak = max(worst_peak, dpeak);
  end
  fprintf('largest deviation at the samples: %.3g of the peak; largest peak difference: %.3g\n', ...
         worst_sample, worst_peak);
end
