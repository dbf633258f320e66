% Reference for tests/identify/test_static_fit.cpp: plain least-squares polyfit (degree 5,
% centred and scaled by Octave) of the measured rotor tables; prints the RMS error and the
% fitted values at points 1, 21, 41, 61, 81. Run from the project root:
%   octave-cli --no-gui tests/identify/gen_static_reference.m
for name = {"tail", "main"}
  d = dlmread(sprintf("scenarios/data/tras_static_%s_rotor.csv", name{1}), ",", 1, 0);
  u = d(:,1); w = d(:,2); F = d(:,3);
  pairs = {u, w, "control_to_speed"; w, F, "speed_to_thrust"; w, u, "speed_to_control"};
  for i = 1:3
    x = pairs{i,1}; y = pairs{i,2};
    [p, S, mu] = polyfit(x, y, 5);
    yf = polyval(p, x, [], mu);
    idx = [1 21 41 61 81];
    printf("%s %s rms=%.12g fit=[%s]\n", name{1}, pairs{i,3}, sqrt(mean((y-yf).^2)), ...
           strjoin(arrayfun(@(v) sprintf("%.12g", v), yf(idx)', "UniformOutput", false), ", "));
  end
end
