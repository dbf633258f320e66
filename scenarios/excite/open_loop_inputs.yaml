# An open-loop experiment for a rig (or its Simulink model) that holds itself: a PRBS on the
# tail rotor and a logarithmic chirp on the main rotor about the hover trim (u_v 0.3048,
# u_h -0.102, `tras model show`). excitation.mat holds `excitation` (a structure with time for
# one From Workspace block, 2 signals), `excitation_u_h`, `excitation_u_v` (one each) and the
# plain vectors t, u_h, u_v. `tras excite scenarios/excite/open_loop_inputs.yaml`
format: tras-excitation/1
name: open-loop-inputs
description: tail rotor PRBS and main rotor log chirp about the hover trim, 40 s
loop: open
Ts: 0.01
duration: 40
lead_in_s: 5
lead_out_s: 2
signals:
  u_h:
    kind: prbs
    offset: -0.102
    amplitude: 0.05
    band: [0, 0.1]           # bits of 10 samples: power mostly below 5 Hz
    limits: [-0.3, 0.1]
    rate_limit: 2            # normalised input per second (48 V/s)
  u_v:
    kind: chirp
    offset: 0.3048
    amplitude: 0.04
    f0_hz: 0.05
    f1_hz: 2
    sweep: log
    limits: [0.2, 0.4]
scenario:
  plant: {model: ../models/inteco.yaml, integrator: rk4, substeps: 2}
  initial_state: {alpha_h: 0, alpha_v: 0, w_h: -1054, w_v: 1929}
