# The paper's PSO without the (Q11, R) redundancy: LQR gains do not change when Q and R are
# scaled together, so per plane the search is over log10(Q11/R) (R stays at its base value),
# the integrator weight relative to the angle weight q_i/Q11 (paper convention: 1) and the
# observer factor (observer poles = factor x controller poles; paper 5 and 0.25).
format: tras-campaign/1
name: paper_pso_ratio
description: PSO 50 x 100 per plane on log10(Q11/R), q_i/Q11, observer factor; decoupled, Eq. 23
scenarios:
  - {file: ../paper_step_tuning.yaml, weight: 1}
controller:
  base: ../controllers/dilqrc_paper.yaml
mode: decoupled
search:
  # Table 3: horizontal log10(538.933 / 0.94) = 2.758, vertical log10(6097.30 / 0.16) = 4.581
  - {name: horizontal.log10_Q11_over_R, lower: 1.76, upper: 3.76}       # linear in the exponent
  - {name: horizontal.qi_over_Q11,      lower: 0.1,  upper: 10,  scale: log}
  - {name: horizontal.observer_factor,  lower: 0.5,  upper: 10,  scale: log}
  - {name: vertical.log10_Q11_over_R,   lower: 3.58, upper: 5.58}
  - {name: vertical.qi_over_Q11,        lower: 0.1,  upper: 10,  scale: log}
  - {name: vertical.observer_factor,    lower: 0.1,  upper: 5,   scale: log}
objective: {metric: st_plus_ov, aggregate: sum}
tuner:
  name: pso
  options: {swarm: 50, iterations: 100}
budget: 5000
seed: 1
threads: 0
