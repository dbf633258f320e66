# REQUIREMENTS AS CONSTRAINTS, demonstrated. paper_pso_ratio.yaml's search with the horizontal
# integrator weight allowed up to 100 x Q11: without requirements PSO (40 x 50 per plane) finds
# ST + OV = 1.331 on the horizontal plane with q_i/Q11 = 41.5, observer factor 1.98, and
# `tras export` refuses it (horizontal GM 4.51 dB < 6 dB, PM 19.2 deg < 30 deg). With
# `requirements: {safety: export}` (export's own check and thresholds: sampled loop stable, GM >=
# 6 dB, PM >= 30 deg on the design model) candidates are ranked feasibility first (Deb's rules)
# and the best (1.539, GM 8.71 dB, PM 32.4 deg) exports. Drop the requirements line to see the
# refusal.
#   tras tune scenarios/campaigns/paper_pso_ratio_safe.yaml && tras export results/paper_pso_ratio_safe/<run>
format: tras-campaign/1
name: dash_try
description: PSO 40 x 50 per plane on log10(Q11/R), q_i/Q11 (to 100), observer factor; export's safety checks required
scenarios:
  - {file: ../paper_step_tuning.yaml, weight: 1}
controller:
  base: ../controllers/dilqrc_paper.yaml
mode: decoupled
search:
  - {name: horizontal.log10_Q11_over_R, lower: 1.76, upper: 3.76}
  - {name: horizontal.qi_over_Q11,      lower: 0.1,  upper: 100, scale: log}
  - {name: horizontal.observer_factor,  lower: 0.5,  upper: 10,  scale: log}
  - {name: vertical.log10_Q11_over_R,   lower: 3.58, upper: 5.58}
  - {name: vertical.qi_over_Q11,        lower: 0.1,  upper: 10,  scale: log}
  - {name: vertical.observer_factor,    lower: 0.1,  upper: 5,   scale: log}
objective: {metric: st_plus_ov, aggregate: sum}
requirements: {safety: export}   # add e.g. settling_time: 3, overshoot: 5, saturation: 0.3
tuner:
  name: pso
  options: {swarm: 10, iterations: 6}
budget: 60
seed: 1
threads: 2
