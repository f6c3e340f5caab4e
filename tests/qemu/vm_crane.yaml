# The crane the SocketCAN test drives (tests/qemu, docs/can.md): a fixed-base crane with a 10 t
# box, no vessel and no sea, so that only the joystick moves it. Each drive ramps up and down
# within about 0.3 s (so each joystick phase shows a clear change of its own axis only), gently
# enough that a stopping boom does not slacken the wire.
liftsim_scenario: 1
name: socketcan_vm_crane
description: Fixed-base crane for the SocketCAN VM test (BJM1/BJM2 in, HIL feedback out)
simulation:
  dt_s: 0.004  # 250 Hz: fewer wake-ups for an emulated guest (no KVM) to keep real time
cranes:
  - id: main
    base: {position_m: [0.0, 0.0, 0.0], yaw_deg: 0.0}
    boom_foot_m: [1.0, 0.0, 5.0]
    boom_length_m: 30.0
    slew: {initial_deg: 0.0, max_speed_degps: 6.0, max_accel_degps2: 20.0}
    luff: {initial_deg: 45.0, min_deg: 10.0, max_deg: 80.0, max_speed_degps: 3.0, max_accel_degps2: 10.0}
    hoist: {initial_paid_out_m: 20.0, min_paid_out_m: 2.0, max_paid_out_m: 100.0, max_speed_mps: 0.5, max_accel_mps2: 1.5}
    wire: {ea_N: 2.6e8}
    payload: box
payloads:
  - id: box
    shape: {type: box, size_m: [2.0, 2.0, 2.0]}
    mass_kg: 10000.0
