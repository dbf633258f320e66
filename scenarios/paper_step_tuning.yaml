# The step scenario the default campaign TUNES on: paper_step.yaml cut to a 12 s horizon.
# Eq. 23 needs the settling time and the overshoot, both decided in the first seconds for any
# candidate worth keeping (tuned ST ~2.3-3.3 s; a candidate not settled by 12 s scores ST = 12
# and is far from the optimum anyway). Measured on dilqrc_paper: RT/ST identical to 1e-4 s
# with the 30 s run; OV differs by ~0.02 % (one encoder count of late limit cycling, 0.5 % of
# 0.3 rad). The tuned controller is then evaluated on the full 30 s paper_step.yaml.
# The integrator stays DP5: RK4 at 10 ms moves the horizontal rise time by up to 0.13 s
# (the slow approach to 0.8 rad is sensitive to one-count changes of the quantised encoder).
format: tras-scenario/1
name: paper-step-tuning
description: paper step, 12 s tuning horizon
plant:
  model: models/inteco.yaml
  integrator: dp5         # as the evaluation scenario (RK4 moves RT by 0.1 s here)
  substeps: 1
Ts: 0.01
duration: 12            # tuning horizon: ~4x the settling times found (see header)
initial_state: {alpha_h: 0, alpha_v: 0}     # beam held level, rotors at rest
reference:
  horizontal: {type: step, time: 0, initial: 0, final: 0.8}
  vertical: {type: step, time: 0, initial: 0, final: 0.3}
quantisation: {encoder_counts_per_turn: 4096}   # the rig's encoders (0 or absent: none)
actuator: {u_h: [-1, 1], u_v: [-1, 1]}           # plant input limits (normalised)
delay_samples: 0                                 # transport delay on the actuator path
failure: {at_end_stop: true, max_rotor_rpm: 12000}   # a run that hits a stop or overspeeds fails
metrics: {settling_band: 0.05, settling: reference}  # the paper: 5 % band
