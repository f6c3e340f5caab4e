# A crane on a fixed base whose slew drive stops within one step (a very high acceleration
# limit), so that the watchdog test measures the watchdog's timing and not the drive's ramp.
liftsim_scenario: 1
name: crane_fast_stop
description: Fixed-base crane for the CAN watchdog integration test
cranes:
  - id: main
    base: {position_m: [0.0, 0.0, 0.0], yaw_deg: 0.0}
    boom_foot_m: [1.0, 0.0, 5.0]
    boom_length_m: 30.0
    slew: {initial_deg: 0.0, max_speed_degps: 6.0, max_accel_degps2: 10000.0}
    luff: {initial_deg: 60.0, min_deg: 10.0, max_deg: 80.0, max_speed_degps: 3.0, max_accel_degps2: 10000.0}
    hoist: {initial_paid_out_m: 20.0, min_paid_out_m: 2.0, max_paid_out_m: 100.0, max_speed_mps: 0.5, max_accel_mps2: 1000.0}
    wire: {ea_N: 2.6e8}
    payload: box
payloads:
  - id: box
    shape: {type: box, size_m: [2.0, 2.0, 2.0]}
    mass_kg: 10000.0
