liftsim_scenario: 1
name: osv_barge_alongside
description: >
  Two floating bodies from real hydrodynamic databases in one sea: the 82.8 m offshore supply
  vessel (ShipX/VERES, scenarios/data/hydro/supply_osv) with its aft pedestal crane holding a
  20 t box over its starboard side, and the ITI barge (WAMIT, 40 m x 40 m,
  scenarios/data/hydro/iti_barge) alongside to starboard. Each body has its own radiation memory
  and wave excitation; they interact only through what connects them (nothing yet: the payload
  hangs from the OSV's crane). A JONSWAP sea from the stern quarter.

simulation:
  dt_s: 0.001
  gravity_mps2: 9.80665

environment:
  water_density_kgpm3: 1025
  waves:
    - {type: jonswap, hs_m: 1.5, tp_s: 8.0, gamma: 3.3, direction_deg: 30, frequencies: 100, seed: 7}

vessels:
  - id: osv
    hull:
      type: veres
      stem: data/hydro/supply_osv/supply
      length_m: 82.8
      beam_m: 19.2
      draft_m: 6.0
      depth_m: 8.0
      # Strip theory's coefficients above ~2 rad/s are not those of a causal system: the memory
      # is identified below (docs/radiation.md).
      radiation: {target_error: 0.005, omega_max_radps: 2.0}
      viscous_roll_damping: true  # VERES's linear viscous roll damping at the roll resonance
    damping_ratio: [0.0, 0.0, 0.0, 0.03, 0.0, 0.0]
    # Soft station keeping, natural periods near 100 s (DP comes later).
    mooring: {surge_Npm: 2.6e4, sway_Npm: 4.0e4, yaw_Nmprad: 1.8e7}

  - id: barge
    position_m: [-30.0, -40.0]  # alongside to starboard, 10.4 m clear of the OSV's side
    hull:
      type: wamit
      stem: data/hydro/iti_barge/barge
      length_m: 40.0
      beam_m: 40.0
      draft_m: 4.0
      depth_m: 10.0
    # The OpenFAST ITI barge platform (PtfmMass, PtfmCM, PtfmRIner/PIner/YIner).
    mass_kg: 5.452e6
    cog_m: [0.0, 0.0, -0.281768]
    radii_of_gyration_m: [11.55, 11.55, 16.33]
    damping_ratio: [0.0, 0.0, 0.0, 0.05, 0.0, 0.0]
    mooring: {surge_Npm: 2.4e4, sway_Npm: 2.4e4, yaw_Nmprad: 8.0e6}

cranes:
  - id: main
    vessel: osv
    base: {position_m: [-30.0, -6.5, 2.0], yaw_deg: 0.0}
    boom_foot_m: [1.5, 0.0, 4.0]
    boom_length_m: 30.0
    slew: {initial_deg: -90, max_speed_degps: 6, max_accel_degps2: 3}
    luff: {initial_deg: 70, min_deg: 10, max_deg: 80, max_speed_degps: 3, max_accel_degps2: 3}
    hoist:
      initial_paid_out_m: 20
      min_paid_out_m: 2
      max_paid_out_m: 200
      max_speed_mps: 0.5
      max_accel_mps2: 0.5
    wire: {ea_N: 2.6e8}
    payload: box1

payloads:
  - id: box1
    shape: {type: box, size_m: [4.0, 4.0, 2.0]}
    mass_kg: 20000
    attachment_m: [0.0, 0.0, 1.0]
