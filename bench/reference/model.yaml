# The work of the straight-line reference loop (bench/bench_kernel.cpp, after
# ../shared/bench/reference_loop.cpp) as a `paper` model file: no rotor-speed damping
# (a1 = a2 = 0), no cos gravity term (A1 = B1), the polynomials' constant terms removed
# (the reference uses F(w) - F(0) and u(w) - u(0)) and speed ranges wide enough never to clamp.
format: tras-model/1
model: paper
description: paper model as the reference loop computes it (benchmark only)
parameters:
  A1: {value: 0.04465, unit: N m}
  B1: {value: 0.04465, unit: N m}
  C1: {value: 9.54136e-3, unit: kg m}
  g: {value: 9.81, unit: m/s^2}
  I_h: {value: 2.7027e-5, unit: s/rpm}
  I_v: {value: 1.64e-4, unit: s/rpm}
  J_h: {value: 0.02683, unit: kg m^2}
  J_v: {value: 0.0300571, unit: kg m^2}
  k_h: {value: 0.00589, unit: N m s/rad}
  k_v: {value: 0.01271, unit: N m s/rad}
  l_m: {value: 0.202, unit: m}
  l_t: {value: 0.216, unit: m}
  a1: {value: 0, unit: N m s/(rad rpm)}
  a2: {value: 0, unit: N m s/(rad rpm)}
characteristics:
  tail:
    kind: polynomial
    speed_to_control: [-1.08e-20, 5.25e-18, 1.43e-12, -8.13e-10, 0.0001534, 0]
    speed_to_thrust: [-4.869e-20, -5.035e-17, 4.64e-12, 7.562e-9, 2.435e-5, 0]
    speed_range_rpm: {value: [-7546, 7771], unit: rpm}
  main:
    kind: polynomial
    speed_to_control: [-1.1e-18, 1.522e-16, -8.796e-12, -1.46e-9, 0.00021664, 0]
    speed_to_thrust: [-1.345e-18, -5.221e-16, 3.513e-11, 2.17e-18, 0.0002012, 0]
    speed_range_rpm: {value: [-2080, 2076], unit: rpm}
limits:
  alpha_h: {value: [-100, 100], unit: rad}
  alpha_v: {value: [-100, 100], unit: rad}
  end_stop: book
