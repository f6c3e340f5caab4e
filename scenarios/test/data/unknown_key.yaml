# Invalid: a misspelt key (boom_lenght_m), which also leaves boom_length_m missing, and a key
# that resembles nothing known.
liftsim_scenario: 1
name: unknown_key
colour: red
cranes:
  - id: yard
    base: {position_m: [0, 0, 0]}
    boom_foot_m: [1, 0, 2]
    boom_lenght_m: 20
    slew: {initial_deg: 0, max_speed_degps: 5, max_accel_degps2: 5}
    luff: {initial_deg: 45, min_deg: 10, max_deg: 80, max_speed_degps: 2, max_accel_degps2: 2}
    hoist: {initial_paid_out_m: 10, min_paid_out_m: 1, max_paid_out_m: 50, max_speed_mps: 0.5, max_accel_mps2: 0.5}
    wire: {ea_N: 1.0e8}
