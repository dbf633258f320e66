# Performance case: 120 s at 100 Hz estimation (+ 30 s validation), ten free parameters,
# delay search. Make the data first:
#   ./build/tests/identify/identify_make_synthetic results/identify-data/synthetic_150s.csv 150
#   ./build/tras identify scenarios/identify/synthetic_120s.yaml
format: tras-identify/1
name: synthetic-120s
description: ten inteco parameters and the delay from 120 s of synthetic data at 100 Hz (30 s validation)
model: ../models/inteco_poly.yaml
data:
  estimation: {file: ../../results/identify-data/synthetic_150s.csv}
  validation_split: 0.2
dynamic:
  free:
    inv_I_h: {min: 1000, max: 200000}
    inv_I_v: {min: 500, max: 50000}
    D_h: {min: 0.001, max: 0.2}
    J_v: {min: 0.001, max: 0.3}
    k_fh: {min: 0, max: 0.1}
    k_fv: {min: 0, max: 0.1}
    g_c: {min: -0.5, max: 0.5}
    g_s: {min: 0, max: 0.5}
    k_hv: {min: -0.1, max: 0.1}
    c_vh: {min: -0.1, max: 0.1}
  outputs: {alpha_h: 1, alpha_v: 1, w_h: 1, w_v: 1}
  segment_s: 5
  delay: {initial: 0, min: 0, max: 3}
  threads: 2
