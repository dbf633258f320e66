# The paper's tuning without its redundancy: with q_i tied to Q11 (the paper's convention) the
# LQR gains depend on Q11/R only, so the paper's 2-D search over (Q11, R) is a 1-D ridge. This
# campaign searches log10(Q11/R) per plane (R stays at the base value; only the ratio matters)
# over the same range of ratios the paper's box spans: horizontal Q11/R in
# [53.89/9.4, 5389.33/0.094], vertical [609.73/1.6, 60973/0.016]. Same PSO, budget, scenario
# and cost as paper.yaml; `tras compare` shows the difference per evaluation spent.
format: tras-campaign/1
name: paper_ratio
description: PSO on log10(Q11/R) per plane (1-D), decoupled, Eq. 23, 12 s tuning step
scenarios:
  - {file: ../paper_step_tuning.yaml, weight: 1}
controller:
  base: ../controllers/dilqrc_paper.yaml
mode: decoupled
search:
  - {name: horizontal.log10_Q11_over_R, lower: 0.7584, upper: 4.7584}
  - {name: vertical.log10_Q11_over_R,   lower: 2.5810, upper: 6.5810}
objective:                   # Eq. 23, F = ST + OV, plus (not in the paper) 100 for a plane that
  {metric: st_plus_ov, aggregate: sum, failure_penalty: 1000, unsettled_penalty: 100}
                             # does not settle: its ST would be just the run length (12 s)
tuner:
  name: pso
  options: {swarm: 50, iterations: 100, w: 1, w_damp: 0.99, c1: 2, c2: 2, vclamp: 0.1}
budget: 5000
seed: 1
threads: 0
