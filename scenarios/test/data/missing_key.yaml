# Invalid: required keys left out (name; the crane's hoist; the wire's ea_N; luff's max_deg).
liftsim_scenario: 1
cranes:
  - id: yard
    base: {position_m: [0, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_length_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 45, min_deg: 10, max_speed_degps: 2, max_accel_degps2: 2}
    wire: {ca_Ns: 1.0e6}
