# An identification experiment in closed loop (tras-excitation/1): the DILQRC holds the rig
# while its references are excited. `tras excite scenarios/excite/closed_loop_references.yaml`
# writes results/excite-closed-loop-references/ (excitation.csv, excitation.mat, scenario.yaml);
# then `tras simulate results/excite-closed-loop-references/scenario.yaml --controller
# scenarios/controllers/dilqrc_inteco_hover.yaml` runs it, and its traces.csv feeds
# `tras identify` (columns t, u_h, u_v, alpha_h, alpha_v, w_h_rpm, w_v_rpm).
format: tras-excitation/1
name: closed-loop-references
description: azimuth multisine (Schroeder phases) and pitch PRBS references about hover, 60 s
loop: closed                 # open: signals u_h, u_v (normalised inputs, +-1 = +-24 V)
Ts: 0.01                     # closed: r_h, r_v (references, rad)
duration: 60                 # the excited window (s), a whole number of samples
lead_in_s: 3                 # held at the offsets before and after
lead_out_s: 2
seed: 7                      # random multisine phases (not used by Schroeder phases)
signals:
  r_h:
    kind: multisine          # equal-amplitude lines on the grid k / period
    offset: 0
    amplitude: 0.35          # peak deviation from the offset (after scaling the sum)
    band_hz: [0.05, 1.0]     # every line of the grid in the band (or frequencies_hz: [...])
    periods: 2               # the window holds 2 periods (grid 1 / 30 s)
    phases: schroeder        # schroeder | random (from the seed)
    limits: [-0.6, 0.6]      # amplitude limits, absolute (rad)
    rate_limit: 1.5          # rad/s
  r_v:
    kind: prbs               # maximal-length PRBS as MATLAB idinput(N, 'prbs', [0 B], levels)
    offset: 0
    amplitude: 0.15          # levels offset +- amplitude (or levels: [lo, hi])
    band: [0, 0.02]          # [0 B], B a fraction of Nyquist: each bit held 1/B = 50 samples
    order: 7                 # register length (default: the shortest whose period covers the window)
    limits: [-0.3, 0.3]
    rate_limit: 1.0          # rad/s: a level change of 0.3 rad takes 30 of the 50 samples
  # chirp: {kind: chirp, offset, amplitude, f0_hz, f1_hz, sweep: linear | log}
  # constant: {kind: constant, offset}
scenario:                    # the scenario that simulates the experiment (scenario.yaml)
  plant: {model: ../models/inteco.yaml, integrator: rk4, substeps: 2}
  initial_state: {alpha_h: 0, alpha_v: 0}
  noise:
    horizontal: {kind: white, stddev: 0.0005, seed: 21}
    vertical: {kind: white, stddev: 0.0005, seed: 22}
  quantisation: {encoder_counts_per_turn: 4096, rpm_step: 4.7}
  delay_samples: 1
