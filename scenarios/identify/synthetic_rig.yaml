# A record resembling a real rig's (the closing note of identification v2): 160 s at 100 Hz,
# the first 120 s estimate, the last 40 s validate. Make the data first:
#   ./build/tests/identify/identify_make_synthetic results/identify-data/synthetic_rig_160s.csv 160 1 --rig
#   ./build/tras identify scenarios/identify/synthetic_rig.yaml
# Truth: see the CSV's first line (delays 1 / 2 samples, main rotor +55 rpm, tail rotor speed
# x0.98, cable spring, an unmodelled main rotor-speed damping, quantisation and noise).
format: tras-identify/1
name: synthetic-rig
description: eleven inteco parameters incl. the cable spring and two rotor speed maps, one delay per input, from 120 s of rig-like synthetic data (40 s validation)
model: ../models/inteco_poly.yaml
data:
  estimation: {file: ../../results/identify-data/synthetic_rig_160s.csv}
  validation_split: 0.25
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
    k_spring: {min: 0, max: 0.05}
    tail.speed_scale: {min: 0.5, max: 2}     # rotor speed maps w' = scale w + offset of the
    main.speed_offset: {min: -500, max: 500}  # characteristic: a steady rotor-speed bias
  outputs: {alpha_h: 1, alpha_v: 1, w_h: 1, w_v: 1}
  segment_s: 5
  delay: {initial: 0, min: 0, max: 3}         # searched per input (or {u_h: {...}, u_v: {...}})
  lead_in_s: 1                                # free runs start from a state fitted to 1 s
  k_step_horizons_s: [0.1, 0.5, 1]            # kstep_validation.csv and the fit table
  bootstrap: {refits: 20, block_s: 10}        # the honest uncertainty -> uncertainty.yaml
  threads: 2
