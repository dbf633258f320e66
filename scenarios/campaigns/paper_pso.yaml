# The paper's tuning (Al-Haddad & Wahid, section 4, Table 2, Eq. 23): PSO with 50 particles x
# 100 iterations per plane, decoupled (the horizontal plane first with the vertical at its base
# settings, then the vertical with the horizontal at its tuned value), cost F = ST + OV of the
# plane being tuned, on the step scenario (its 12 s tuning cut, paper_step_tuning.yaml). The
# search is the paper's (Q11, R) per plane, in log
# scale around Table 3 (horizontal 538.933 / 0.94, vertical 6097.30 / 0.16), one decade each
# way. Note: LQR gains depend on Q11/R only (q_i = Q11, paper convention), so this 2-D search is
# a 1-D ridge; paper_pso_ratio.yaml searches without that redundancy.
format: tras-campaign/1
name: paper_pso
description: PSO 50 x 100 per plane on (Q11, R), decoupled, Eq. 23, paper step scenario
scenarios:
  - {file: ../paper_step_tuning.yaml, weight: 1}   # relative to this file (12 s step)
controller:
  base: ../controllers/dilqrc_paper.yaml         # Table 3 design, observers 5x / 0.25x, Kb = 1
mode: decoupled                                  # decoupled | joint (one search, both planes)
search:                                          # scale: log = searched in log10 space
  - {name: horizontal.Q11, lower: 53.8933, upper: 5389.33, scale: log}
  - {name: horizontal.R,   lower: 0.094,   upper: 9.4,     scale: log}
  - {name: vertical.Q11,   lower: 609.730, upper: 60973.0, scale: log}
  - {name: vertical.R,     lower: 0.016,   upper: 1.6,     scale: log}
objective:
  metric: st_plus_ov          # Eq. 23, F = ST [s] + OV [%]; or {weighted: {iae: 1, st: 1, ...}}
  aggregate: sum              # over scenarios (weights applied): sum | mean | max
  failure_penalty: 1000       # failed run: P (2 - t_fail / T); failed design: 2 P
tuner:
  name: pso                   # Table 2: w = 1, w_damp = 0.99, c1 = c2 = 2
  options: {swarm: 50, iterations: 100, w: 1, w_damp: 0.99, c1: 2, c2: 2, vclamp: 0.1}
budget: 5000                  # evaluations per plane (50 x 100)
seed: 1
threads: 0                    # 0: all cores (the result does not depend on it)
