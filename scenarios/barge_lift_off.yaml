# Step 1 of an offshore lift ("lifting off"): the OSV's crane, rigged with a two-fall hook block
# and a four-leg sling set, is hooked on to a 20 t box resting on the deck of the barge alongside,
# with the rope just taut: ready to lift off (snatch loads, re-contact with the deck as the barge
# and the OSV move apart in the waves).
# The vessels and the sea are those of osv_barge_alongside.yaml. Format: docs/scenarios.md.
liftsim_scenario: 1
name: barge_lift_off
description: >-
  OSV (VERES database) with its aft crane slewed over the ITI barge (WAMIT database) alongside to
  starboard; a 20 t, 4 m x 4 m x 2 m box rests on the barge's deck, 3 m inside its port edge,
  rigged with four 5 m slings to a 1.5 t hook block on two falls, the rope just taut.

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
      radiation: {target_error: 0.005, omega_max_radps: 2.0}
      viscous_roll_damping: true
    damping_ratio: [0.0, 0.0, 0.0, 0.03, 0.0, 0.0]
    mooring: {surge_Npm: 2.6e4, sway_Npm: 4.0e4, yaw_Nmprad: 1.8e7}

  # Alongside to starboard: its port side at y = -20 m in W, 10.4 m clear of the OSV's side.
  # Deck at z = depth - draft = 6 m in its frame.
  - id: barge
    position_m: [-30.0, -40.0]
    hull:
      type: wamit
      stem: data/hydro/iti_barge/barge
      length_m: 40.0
      beam_m: 40.0
      draft_m: 4.0
      depth_m: 10.0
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
    # Over the starboard side. At 60 deg the radius is 1.5 + 30 cos 60 = 16.5 m: the tip is at
    # y = -23 m in W (over the barge, 3 m inside its port edge), 32 m above the waterline.
    slew: {initial_deg: -90, max_speed_degps: 6, max_accel_degps2: 3}
    luff: {initial_deg: 60, min_deg: 10, max_deg: 80, max_speed_degps: 3, max_accel_degps2: 3}
    # Two falls: the hook moves at half the line speed (0.5 m/s at full speed). initial_paid_out_m
    # is left out: the rope starts just taut (about 2 x 19.9 m), the box resting on the deck.
    hoist:
      min_paid_out_m: 4
      max_paid_out_m: 400
      max_speed_mps: 1.0
      max_accel_mps2: 0.5
      falls: 2
      power_kW: 300  # full line speed up to a line pull of 300 kN
      brake_capacity_N: 3.0e5  # 1.2 x the line pull at the chart's 50 t (245 kN a fall)
      efficiency: 0.95
    # 64 mm rope as in osv_lift_in_air.yaml (EA of one fall), 17 kg/m; 35 m of it between the
    # drum and the tip sheave (up the boom) and in the dead end.
    wire: {ea_N: 2.6e8, mass_kgpm: 17, fixed_length_m: 35}
    # Four 5 m legs to the box's top corners (the default padeyes): 2.83 m from the centre, the
    # legs stand 55 deg above horizontal, the hook 4.1 m above the box's top. 32 mm wire-rope
    # slings: EA = 0.6 d^2 x 100 GPa = 6.1e7 N.
    rigging:
      hook_mass_kg: 1500
      slings: {length_m: 5.0, ea_N: 6.1e7}
    # SWL of the main hoist (two falls) against radius, and the offshore derating with Hs.
    control:
      load_chart:
        radius_m: [8, 12, 16, 20, 25, 31.5]
        capacity_kg: [50000, 45000, 36000, 28000, 20000, 14000]
      derating: {hs_m: [0.5, 1.5, 2.5, 3.5], factor: [1.0, 0.9, 0.75, 0.55]}
    payload: box1

payloads:
  - id: box1
    shape: {type: box, size_m: [4.0, 4.0, 2.0]}
    mass_kg: 20000
    # On the barge's deck (z left out: the box's bottom on the deck), under the boom tip: at
    # x = -30 m, y = -23 m in W, i.e. [0, 17] in the barge's frame.
    initial: {on: barge, position_m: [0.0, 17.0], yaw_deg: 0}

# Contacts on (the default): the box against both hulls (deck volumes, keel to deck).
contacts: {restitution: 0.2, friction: 0.3}
