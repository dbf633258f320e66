# Joint tuning: one PSO search over both planes' (Q11, R) at once, cost = ST + OV of BOTH planes
# on the coupled nonlinear `inteco` model (the paper tunes each plane alone; this shows what the
# cross-coupling costs the decoupled result). Same scenario, bounds and PSO as paper.yaml; the
# budget is the decoupled campaign's total (2 x 5000).
format: tras-campaign/1
name: paper_joint
description: PSO 50 x 200 over both planes' (Q11, R) jointly, Eq. 23 summed over the planes
scenarios:
  - {file: ../paper_step_tuning.yaml, weight: 1}
controller:
  base: ../controllers/dilqrc_paper.yaml
mode: joint
search:
  - {name: horizontal.Q11, lower: 53.8933, upper: 5389.33, scale: log}
  - {name: horizontal.R,   lower: 0.094,   upper: 9.4,     scale: log}
  - {name: vertical.Q11,   lower: 609.730, upper: 60973.0, scale: log}
  - {name: vertical.R,     lower: 0.016,   upper: 1.6,     scale: log}
objective:
  {metric: st_plus_ov, aggregate: sum, failure_penalty: 1000, unsettled_penalty: 100}
tuner:
  name: pso
  options: {swarm: 50, iterations: 200, w: 1, w_damp: 0.99, c1: 2, c2: 2, vclamp: 0.1}
budget: 10000
seed: 1
threads: 0
