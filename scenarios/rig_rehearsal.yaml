# The real-time rehearsal's scenario: the paper's step for 3 s at 100 Hz, served by
#   tras plant scenarios/rig_rehearsal.yaml
# and controlled by an exported gain file in real time:
#   tras rig GAINS.json scenarios/rig_rehearsal.yaml
format: tras-scenario/1
name: rig-rehearsal
description: "the paper step (0.8 rad azimuth, 0.3 rad pitch) for 3 s, the real-time rehearsal (tras plant + tras rig)"
plant:
  model: models/inteco.yaml
  integrator: dp5         # the paper: Simulink ode5 at 10 ms
  substeps: 1
Ts: 0.01
duration: 3
initial_state: {alpha_h: 0, alpha_v: 0}     # beam held level, rotors at rest
reference:
  horizontal: {type: step, time: 0, initial: 0, final: 0.8}
  vertical: {type: step, time: 0, initial: 0, final: 0.3}
quantisation: {encoder_counts_per_turn: 4096}   # the rig's encoders (0 or absent: none)
actuator: {u_h: [-1, 1], u_v: [-1, 1]}           # plant input limits (normalised)
delay_samples: 0                                 # transport delay on the actuator path
failure: {at_end_stop: true, max_rotor_rpm: 12000}   # a run that hits a stop or overspeeds fails
metrics: {settling_band: 0.05, settling: reference}  # the paper: 5 % band
