# Invalid: five shipyard cranes, one more than kMaxCranes (4).
liftsim_scenario: 1
name: too_many_cranes
cranes:
  - id: c0
    base: {position_m: [0, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 2}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 1.0e8}
  - id: c1
    base: {position_m: [50, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 2}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 1.0e8}
  - id: c2
    base: {position_m: [100, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 2}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 1.0e8}
  - id: c3
    base: {position_m: [150, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 2}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 1.0e8}
  - id: c4
    base: {position_m: [200, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 2}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 1.0e8}
