# ROBUST VARIANT of the default campaign (paper.yaml): the same search, objective and PSO, but
# every candidate is scored on N = 16 plant models sampled from the inteco model (the same 16
# models for every candidate: common random numbers from the uncertainty seed), and its cost is
# the CVaR at 0.75 of its per-model costs (the mean of its 4 worst models). Real rigs differ
# from their model (the held-out record shows large spreads in some parameters), so:
#   inertias D_h, E_h, J_v, frictions k_fh, k_fv and the sin gravity term g_s  +-20 % uniform,
#   the transport delay on the actuator path 0..2 samples (uniform).
# The nominal best (paper.yaml tuned on the nominal model, nested in nominal/paper/run/) and the
# base controller are evaluated on the same models; robust.json / robust.csv hold the spread of
# ST, OV, IAE and TV over the models for base, nominal and robust controllers.
#   tras tune scenarios/campaigns/paper_robust.yaml
format: tras-campaign/1
name: paper_robust
description: the paper's PSO tuning, CVaR 0.75 over 16 sampled models (+-20 % inertias, friction, g_s; delay 0-2 samples)
scenarios:
  - {file: ../paper_step_tuning.yaml, weight: 1}
controller:
  base: ../controllers/dilqrc_paper.yaml
mode: decoupled
search:
  - {name: horizontal.Q11, lower: 53.8933, upper: 5389.33, scale: log}
  - {name: horizontal.R,   lower: 0.094,   upper: 9.4,     scale: log}
  - {name: vertical.Q11,   lower: 609.730, upper: 60973.0, scale: log}
  - {name: vertical.R,     lower: 0.016,   upper: 1.6,     scale: log}
objective:
  {metric: st_plus_ov, aggregate: sum, failure_penalty: 1000, unsettled_penalty: 100}
uncertainty:
  models: 16
  seed: 11
  aggregate: cvar
  level: 0.75
  parameters:
    - {name: D_h,  relative: 0.2}
    - {name: E_h,  relative: 0.2}
    - {name: J_v,  relative: 0.2}
    - {name: k_fh, relative: 0.2}
    - {name: k_fv, relative: 0.2}
    - {name: g_s,  relative: 0.2}
    - {name: delay_samples, range: [0, 2]}
  nominal_campaign: paper.yaml
tuner:
  name: pso
  options: {swarm: 50, iterations: 100, w: 1, w_damp: 0.99, c1: 2, c2: 2, vclamp: 0.1}
budget: 5000
seed: 1
threads: 0
