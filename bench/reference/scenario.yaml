# The closed-loop work of the straight-line reference loop (bench/bench_kernel.cpp): the
# reference's model (model.yaml), RK4 at Ts = 10 ms, 30 s, steps 0.8 / 0.3 rad from rest,
# no quantisation, no delay, actuator +-1. Run with scenarios/controllers/dilqrc_paper.yaml.
format: tras-scenario/1
name: reference-loop
description: the straight-line reference loop's work (benchmark only)
plant:
  model: model.yaml
  integrator: rk4
  substeps: 1
Ts: 0.01
duration: 30
initial_state: {alpha_h: 0, alpha_v: 0}
reference:
  horizontal: {type: step, time: 0, initial: 0, final: 0.8}
  vertical: {type: step, time: 0, initial: 0, final: 0.3}
actuator: {u_h: [-1, 1], u_v: [-1, 1]}
delay_samples: 0
failure: {at_end_stop: false, max_rotor_rpm: 1e9}
metrics: {settling_band: 0.05, settling: reference}
