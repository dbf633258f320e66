# The Pareto front of the paper plane pair (issue 14): the paper's cost F = ST + OV (Eq. 23,
# both planes summed, 100 for a plane that does not settle) against the control effort's total
# variation TV (both planes), which the paper's single cost hides. Same scenario, base and
# (Q11, R) bounds as paper.yaml, searched jointly by pagmo2's NSGA-II (population 40, 100
# generations); the front over every evaluation goes to front.json / front.csv and its knee
# (nearest the utopia point in normalised objectives) becomes the best, so `tras export` works
# on it. `pick: {weights: [1, 0]}` would pick the best ST + OV of the front instead.
#   tras tune scenarios/campaigns/paper_front.yaml
format: tras-campaign/1
name: paper_front
description: NSGA-II front of ST + OV vs TV over both planes' (Q11, R), knee pick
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
objectives: [st_ov, tv]
pick: knee
tuner:
  name: nsga2
  options: {population: 40}
budget: 4000
seed: 1
threads: 0
