# The paper's published results (Al-Haddad & Wahid, "Decoupled integral LQR controller with
# anti-windup compensator for MIMO TRAS"), transcribed for side-by-side comparison. Tables 4-7
# are HARDWARE results on a real TRAS (the CCPIDC rows are Pandey et al.'s cross-coupled PID);
# the workbench's numbers are simulations of the `inteco` model, so expect agreement in
# character, not in digits. Table 3 is the paper's PSO result (Q11 and R per plane; q_i = Q11).
# Units: RT, ST [s]; OV [%]; IAE [rad s]; IAC [s] (integral of |u|, u normalised); TV [-].
format: tras-paper-tables/1
source: Al-Haddad & Wahid, TRAS DILQRC paper (../../../shared/seed/dilqrc-tras-paper.md)
table3:
  horizontal: {Q11: 538.933, R: 0.94}
  vertical: {Q11: 6097.30, R: 0.16}
experiments:
  step:                     # Tables 4 (RT, ST, OV) and 5 (IAE, IAC, TV): 0.8 / 0.3 rad steps
    CCPIDC:
      horizontal: {rt: 2.02, st: 3.42, ov: 0.00, iae: 1.96, iac: 7.29, tv: 201.52}
      vertical: {rt: 1.08, st: 8.90, ov: 62.09, iae: 0.97, iac: 10.86, tv: 87.58}
    DILQRC:
      horizontal: {rt: 1.22, st: 1.83, ov: 0.48, iae: 0.89, iac: 6.34, tv: 145.52}
      vertical: {rt: 2.16, st: 2.60, ov: 1.24, iae: 0.52, iac: 10.81, tv: 16.93}
  square:                   # Table 6: square waves 0.8 rad / 0.025 Hz, 0.3 rad / 0.03 Hz
    CCPIDC:
      horizontal: {iae: 15.76, iac: 25.09, tv: 2050.10}
      vertical: {iae: 10.49, iac: 24.64, tv: 725.29}
    DILQRC:
      horizontal: {iae: 11.25, iac: 22.66, tv: 756.96}
      vertical: {iae: 7.93, iac: 25.15, tv: 66.44}
  disturbance:              # Table 7: step with a 0.2 rad output disturbance at t = 25 s
    CCPIDC:
      horizontal: {iae: 2.20, iac: 7.49, tv: 416.03}
      vertical: {iae: 1.31, iac: 8.22, tv: 126.60}
    DILQRC:
      horizontal: {iae: 1.16, iac: 8.60, tv: 199.71}
      vertical: {iae: 0.86, iac: 9.37, tv: 21.81}
