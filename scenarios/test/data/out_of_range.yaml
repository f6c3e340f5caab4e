# Invalid: values out of their ranges.
liftsim_scenario: 1
name: out_of_range
simulation:
  dt_s: 0.5
cranes:
  - id: yard
    base: {position_m: [0, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: -20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 85, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 2}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 60, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 1.0e8}
    payload: box1
payloads:
  - id: box1
    shape: {type: box, size_m: [2, 2, 2]}
    mass_kg: 0
