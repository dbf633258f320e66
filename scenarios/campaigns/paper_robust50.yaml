# ROBUST VARIANT over 50 MODELS: paper_robust.yaml (the paper's search, objective and PSO,
# 2 x 5000 candidates, CVaR 0.75) with every candidate scored on N = 50 plant models sampled
# with the same uncertainty (+-20 % D_h, E_h, J_v, k_fh, k_fv, g_s; delay 0..2 samples; seed 11):
# 500 000 closed-loop runs of the 12 s tuning step, the campaign-level speed target of issue 15
# (< 60 s wall on 2 cores). The CVaR at 0.75 is the mean of each candidate's 13 worst models
# (ceil(0.25 x 50)). As there, after the tuning the nominal campaign (paper.yaml, nested in
# nominal/paper/run/) is run (or resumed) and the spread of base, nominal and robust best is written.
#   tras tune scenarios/campaigns/paper_robust50.yaml
format: tras-campaign/1
name: paper_robust50
description: the paper's PSO tuning, CVaR 0.75 over 50 sampled models (+-20 % inertias, friction, g_s; delay 0-2 samples)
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
  models: 50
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
