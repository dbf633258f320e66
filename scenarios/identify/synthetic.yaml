# Identification config (tras-identify/1): `tras identify scenarios/identify/synthetic.yaml`
# writes results/identify-synthetic/ (model.yaml, report.md, identification.json,
# fit_estimation.csv, fit_validation.csv, static_fit.csv, replay.yaml, inputs/).
# Data: synthetic_40s.csv, made by tests/identify/make_synthetic.cpp from inteco_poly.yaml with
# ten parameters changed (the truth is in the file's first line), a one-sample input delay,
# encoder quantisation (4096 counts/turn), 4.7 rpm tachometer steps and white noise.
format: tras-identify/1
name: synthetic
description: ten inteco parameters and the transport delay from 30 s of synthetic closed-loop data (10 s validation)
model: ../models/inteco_poly.yaml   # base model: initial values, fixed parameters, characteristics
data:
  estimation:
    file: synthetic_40s.csv         # CSV (by extension) or .mat (v5 / v7.3)
    # Column mapping: signal -> CSV column (optional; default t, u_h, u_v, alpha_h, alpha_v,
    # w_h_rpm, w_v_rpm, absent ones allowed). {column: name, scale: factor} converts units.
    mapping: {t: t, u_h: u_h, u_v: u_v, alpha_h: alpha_h, alpha_v: alpha_v, w_h: w_h_rpm, w_v: w_v_rpm}
    # range_s: [0, 40]              # optional time window
  validation_split: 0.25            # the last 25 % validates; or `validation: {file, mapping}`
  # resample: false                 # true: interpolate a non-uniform record onto Ts (below)
  # Ts: 0.01
  # A MATLAB/Simulink log (structure with time, e.g. a Scope "Structure With Time" export):
  #   estimation:
  #     file: rig_log.mat
  #     mapping:
  #       t: {var: ScopeData}                        # time of plain vectors (default: the first struct's)
  #       u_h: {var: ScopeData, signal: 1, column: 1}   # ScopeData.signals(1).values(:, 1)
  #       u_v: {var: ScopeData, signal: 1, column: 2}
  #       alpha_h: {var: ScopeData, signal: 2, column: 1}
  #       alpha_v: {var: pitch_deg, scale: 0.017453292519943295}   # a plain vector in degrees
  #       w_h: {var: rt_speeds, signal: 1}           # another structure: taken with its own .time;
  #                                                  # all are aligned on the common time range
  #                                                  # (exact samples; what is cut is reported)
dynamic:
  free:                             # parameters to estimate, physical bounds (others stay fixed)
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
    # main.speed_offset: {min: -500, max: 500}   # rotor speed maps w' = scale w + offset
    # tail.speed_scale: {min: 0.5, max: 2}       # (a steady rotor-speed bias)
    # also: l_t, l_m (thrust scales), E_h, k_c, a_h, a_v. A common scale of a plane's thrust arm,
    # inertia, friction and torques is not identifiable: keep l_t / l_m fixed when freeing those.
  outputs: {alpha_h: 1, alpha_v: 1, w_h: 1, w_v: 1}   # weights (residuals are divided by each output's std)
  segment_s: 5                      # multiple-shooting segments (initial states estimated)
  delay: {initial: 0, min: 0, max: 3}   # transport delays (samples), searched per input;
                                        # or {u_h: {initial, min, max}, u_v: {...}}
  substeps: 1                       # RK4 steps per sample
  continuity_weight: 10
  max_iterations: 100
  threads: 2
  k_step: 100                       # k-step-ahead fit horizon (samples) for drifting outputs
  k_step_horizons_s: [0.1, 0.5, 1]  # kstep_validation.csv and the fit table's k-step columns
  lead_in_s: 1                      # free runs start from a state fitted to the first second
  bootstrap: {refits: 10}           # re-fits on resampled segments -> uncertainty.yaml
static:                             # rotor characteristics from the measured tables
  tail: ../data/tras_static_tail_rotor.csv
  main: ../data/tras_static_main_rotor.csv
  paper_model: ../models/paper.yaml # the paper's Eqs. 4, 5, 9, 10, for the comparison
  degree: 5
  monotone: true
  loss: none                        # none | huber | cauchy | soft_l1 (robust)
  use_in_model: false               # true: model.yaml takes the fitted polynomials
