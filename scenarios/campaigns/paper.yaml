# THE DEFAULT CAMPAIGN (README quick start): the paper's whole workflow in one run.
#  1. PSO-tuned DILQRC as the paper (section 4, Table 2, Eq. 23): 50 particles x 100 iterations
#     per plane, decoupled, cost F = ST + OV of the plane being tuned, search over (Q11, R) in
#     log scale one decade around Table 3, q_i = Q11 (the paper's convention), observers 5x /
#     0.25x the controller poles, Kb = 1. Tuned on the 12 s tuning step (paper_step_tuning.yaml
#     explains why 12 s is enough; the 30 s step gives the same optimum region).
#  2. A CCPIDC baseline tuned the same way (ccpidc_pso.yaml), and the hand-tuned CCPIDC that
#     resembles the paper's hardware CCPIDC (ccpidc_manual.yaml).
#  3. Tuned DILQRC and both CCPIDCs on the paper's step, square-wave and disturbance scenarios;
#     Tables 3-7 printed next to the paper's (hardware) values; the observer study of Fig. 3;
#     the linear analysis of the tuned design (section 7, Fig. 5).
#   tras tune scenarios/campaigns/paper.yaml
format: tras-campaign/1
name: paper
description: the paper reproduced - PSO-tuned DILQRC vs CCPIDC, Tables 3-7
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
objective:                   # Eq. 23, F = ST + OV, plus (not in the paper) 100 for a plane that
  {metric: st_plus_ov, aggregate: sum, failure_penalty: 1000, unsettled_penalty: 100}
                             # does not settle: its ST would be just the run length (12 s)
tuner:
  name: pso
  options: {swarm: 50, iterations: 100, w: 1, w_damp: 0.99, c1: 2, c2: 2, vclamp: 0.1}
budget: 5000
seed: 1
threads: 0
assess:
  label: DILQRC
  scenarios:
    - {file: ../paper_step.yaml, paper: step}                # Tables 4 and 5
    - {file: ../paper_square.yaml, paper: square}            # Table 6
    - {file: ../paper_disturbance.yaml, paper: disturbance}  # Table 7
  baselines:
    - {label: CCPIDC (PSO), campaign: ccpidc_pso.yaml, paper: CCPIDC}
    - {label: CCPIDC (manual), controller: ../controllers/ccpidc_manual.yaml, paper: CCPIDC}
  observer_study: {scenario: ../paper_noisy_sine.yaml, fast: 5, slow: 0.25}   # Fig. 3
  paper: ../data/paper_tables.yaml
