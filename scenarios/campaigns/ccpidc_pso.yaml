# The CCPIDC baseline tuned the way the paper tunes the DILQRC: PSO (Table 2 settings), 50 x 100
# per plane, decoupled (the PIDs driving u_h first, cost = the horizontal plane's ST + OV; then
# those driving u_v), on the 12 s tuning step. The paper compares against Pandey et al.'s
# CCPIDC, whose gains are not published; ccpidc_manual.yaml (hand-tuned to look like it) is the
# starting point. A PID belongs to the plane of the input it drives: h_to_uh and v_to_uh
# (pitch error -> tail rotor) are horizontal; v_to_uv and h_to_uv are vertical.
format: tras-campaign/1
name: ccpidc_pso
description: PSO 50 x 100 per plane on the CCPIDC gains, decoupled, Eq. 23, 12 s tuning step
scenarios:
  - {file: ../paper_step_tuning.yaml, weight: 1}
controller:
  base: ../controllers/ccpidc_manual.yaml
mode: decoupled
search:
  - {name: h_to_uh.kp, lower: 0.1, upper: 5, scale: linear}
  - {name: h_to_uh.ki, lower: 0, upper: 2, scale: linear}
  - {name: h_to_uh.kd, lower: 0, upper: 5, scale: linear}
  - {name: v_to_uh.kp, lower: -1, upper: 1, scale: linear}
  - {name: v_to_uv.kp, lower: 0.05, upper: 3, scale: linear}
  - {name: v_to_uv.ki, lower: 0, upper: 2, scale: linear}
  - {name: v_to_uv.kd, lower: 0, upper: 3, scale: linear}
  - {name: h_to_uv.kp, lower: -1, upper: 1, scale: linear}
objective:                   # Eq. 23, F = ST + OV, plus (not in the paper) 100 for a plane that
  {metric: st_plus_ov, aggregate: sum, failure_penalty: 1000, unsettled_penalty: 100}
                             # does not settle: its ST would be just the run length (12 s)
tuner:
  name: pso
  options: {swarm: 50, iterations: 100, w: 1, w_damp: 0.99, c1: 2, c2: 2, vclamp: 0.1}
budget: 5000
seed: 1
threads: 0
