# Fig. 3 of the paper: the vertical plane follows a sinusoid under measurement noise of "noise
# power 0.1"; a fast observer (5x) passes the noise to the control, the slow one (0.25x)
# smooths it. The paper gives neither the sinusoid nor the noise level in units we can use.
# Named choice: white noise of standard deviation 0.01 rad (6.5 counts of the 4096-count
# encoder) on the measured pitch, a 0.2 rad, 0.05 Hz sinusoid.
# Why not variance 0.1 rad^2 (0.316 rad rms, what "noise power 0.1" reads as): that noise is
# 1.6 x the sine's amplitude; with it BOTH observers fail on the inteco model (the slow one
# keeps the main rotor saturated 82 % of the run, the pitch sits near its rest angle), while the
# paper's Fig. 3(b) tracks. At 0.01 rad the slow observer tracks (saturated 1.3 %, IAE as
# without noise) and the fast one fails as Fig. 3(a) shows (saturated 99 %): its sampled loop
# has a negative lower gain margin (-6.8 dB), so the loss of gain under noise-driven saturation
# destabilises it; it fails from 0.002 rad (1.3 counts) up. Band-limited noise as Simulink's
# block: {kind: band_limited, power: P, sample_time: Tn} (variance P / Tn held for Tn); P = 1e-6
# at Tn = 0.01 is this level.
format: tras-scenario/1
name: paper-noisy-sine
description: vertical sinusoid 0.2 rad @ 0.05 Hz with white measurement noise (0.01 rad rms), 40 s
plant: {model: models/inteco.yaml, integrator: dp5, substeps: 1}
Ts: 0.01
duration: 40
initial_state: {alpha_h: 0, alpha_v: 0}
reference:
  horizontal: {type: constant, value: 0}
  vertical: {type: sine, amplitude: 0.2, frequency_hz: 0.05, offset: 0}
noise:
  vertical: {kind: white, stddev: 0.01, seed: 7}
failure: {at_end_stop: true}
