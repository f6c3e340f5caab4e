# A heavy lift in a shipyard: a goliath (gantry) crane on the quay over a 150 t steel block (a
# ship's hull section) resting on the quay, rigged to its two trolleys, the upper one on the
# girder and the lower one under it (portal: goliath), each with a four-fall hook block and two
# slings to one side of the block, the ropes just taut: ready to hoist it off the quay (the
# hoists take up the slack, then its weight), travel it along the rails, trolley it across the
# span, lower it back, or tilt it (pendulum motion of the block under the portal's and the
# trolleys' accelerations). The lift points are 2 m and 4 m either side of the block's centre
# of gravity: by the lever rule, once it hangs, the upper hoist carries 2/3 of it (100 t), the
# lower 1/3 (50 t). No vessel and no sea state: calm water, the crane fixed to the world. The
# quay is a ground box (contacts.ground), its top at the rails' level (z = 3 m); the block rests
# on it (payloads[0].initial: on: quay) until it is lifted, and lands on it when lowered.
# Format: docs/scenarios.md.
liftsim_scenario: 1
name: shipyard_gantry_lift
description: >-
  Shipyard goliath crane, 60 m span, 50 m under the upper trolley (400 t girder, two 150 t legs,
  60 t upper and 40 t lower trolley), fixed on its rails on the quay; a 150 t, 12 m x 10 m x 4 m
  steel block rests on the quay, rigged to both trolleys' hook blocks (6 t and 4 t, four falls
  each, the ropes just taut) with two 12.6 m slings each: 100 t on the upper hoist and 50 t on
  the lower once lifted.

simulation:
  dt_s: 0.001
  gravity_mps2: 9.80665

environment:
  water_density_kgpm3: 1025  # calm water: no waves, no current

cranes:
  - id: goliath
    kind: gantry
    # The rail frame C: x along the rails, z up, origin at rail level mid-span; the rails on the
    # quay, 3 m above the still water level. With no vessel the crane is fixed to the world.
    base: {position_m: [0.0, 0.0, 3.0], yaw_deg: 0.0}
    gantry:
      span_m: 60       # between the legs' centre lines
      height_m: 50     # rail level to the trolley's frame, on the girder's centre line
      girder: {mass_kg: 400000, width_m: 6.0, depth_m: 8.0}  # box girder across the span
      legs: {mass_kg: 150000, width_m: 4.0}                  # each of the two legs
      trolley: {mass_kg: 60000, size_m: [10.0, 8.0, 4.0], center_m: [0.0, 0.0, 2.0]}
      # The hoist rope leaves the trolley's sheave block 1.5 m below its frame: the hoist point
      # is 3 + 50 - 1.5 = 51.5 m above the water at travel 0, trolley 0.
      hoist_point_m: [0.0, 0.0, -1.5]
    # 200 m of rails (end stops at +-100 m); a goliath's portal travels at up to 30 m/min.
    travel: {initial_m: 0.0, min_m: -100.0, max_m: 100.0, max_speed_mps: 0.5, max_accel_mps2: 0.2}
    # The trolley stays 5 m inside the legs (abs(min_m), abs(max_m) <= span_m / 2 = 30 m); it
    # starts 2 m to the -y side of mid-span, above its padeyes on the block.
    trolley: {initial_m: -2.0, min_m: -25.0, max_m: 25.0, max_speed_mps: 0.5, max_accel_mps2: 0.2}
    # Four falls: the hook moves at a quarter of the line speed (0.1 m/s, 6 m/min, at full
    # speed). initial_paid_out_m left out: the rope starts just taut to the hook above the
    # resting block (its slings stand 11.6 m above the padeyes on its top, z = 7 m: the hook at
    # z = 18.6 m, 32.9 m under the hoist point: 131.8 m paid out). Hook limits: up to 3 m under
    # the trolley (12 m), down to about 0.5 m below the just-taut hook (134 m), to set the block
    # down and slacken the slings.
    hoist:
      min_paid_out_m: 12
      max_paid_out_m: 134
      max_speed_mps: 0.4
      max_accel_mps2: 0.2
      falls: 4
      power_kW: 250            # full line speed up to a line pull of 625 kN
      brake_capacity_N: 6.1e5  # 1.25 x the line pull at the chart's 200 t (490 kN a fall)
      efficiency: 0.96
    # 64 mm rope (EA of one fall, as the OSV crane's), 17 kg/m; 40 m of it between the drum on
    # the girder and the trolley's sheaves, and in the dead end.
    wire: {ea_N: 2.6e8, mass_kgpm: 17, fixed_length_m: 40}
    # Two 12.6 m slings to the padeyes 2 m to the -y side of the block's centre, 5 m either side
    # of it along x: 67 deg above horizontal. 48 mm wire-rope slings: EA = 0.6 d^2 x 100 GPa =
    # 1.4e8 N.
    rigging:
      hook_mass_kg: 6000
      slings:
        length_m: 12.6
        ea_N: 1.4e8
        padeyes_m: [[5.0, -2.0, 2.0], [-5.0, -2.0, 2.0]]
    # 200 t SWL anywhere across the span (the chart's radius is the trolley's outreach from the
    # rails' centre line).
    control:
      load_chart:
        radius_m: [0, 30]
        capacity_kg: [200000, 200000]
    payload: block

  # The lower trolley, running on the girder's bottom flange (46 m above the rails, the girder
  # being 8 m deep about 50 m) with its own hoist: on the portal of goliath, whose rails, travel
  # drive (it moves both trolleys), span, girder and legs it shares (no base, travel, span_m,
  # girder or legs here). The trolleys are at different heights and may pass each other; their
  # ropes' and hooks' clearance is not modelled.
  - id: goliath_lower
    kind: gantry
    portal: goliath
    gantry:
      height_m: 46
      trolley: {mass_kg: 40000, size_m: [8.0, 6.0, 3.0], center_m: [0.0, 0.0, -1.5]}
      # The hoist rope leaves its sheave block at the trolley's underside: 3 + 46 - 3 = 46 m
      # above the water.
      hoist_point_m: [0.0, 0.0, -3.0]
    # 4 m to the +y side of mid-span, above the block's other pair of padeyes.
    trolley: {initial_m: 4.0, min_m: -25.0, max_m: 25.0, max_speed_mps: 0.5, max_accel_mps2: 0.2}
    # Four falls, just taut: its hook 27.4 m under the hoist point, level with the upper
    # trolley's at z = 18.6 m (109.8 m paid out). Hook limits: up to 3 m under the trolley
    # (12 m), down to about 0.5 m below the just-taut hook (112 m).
    hoist:
      min_paid_out_m: 12
      max_paid_out_m: 112
      max_speed_mps: 0.4
      max_accel_mps2: 0.2
      falls: 4
      power_kW: 150            # full line speed up to a line pull of 375 kN
      brake_capacity_N: 3.1e5  # 1.25 x the line pull at the chart's 100 t (245 kN a fall)
      efficiency: 0.96
    wire: {ea_N: 2.6e8, mass_kgpm: 17, fixed_length_m: 40}
    # Two 12.6 m slings to the padeyes 4 m to the +y side of the block's centre.
    rigging:
      hook_mass_kg: 4000
      slings:
        length_m: 12.6
        ea_N: 1.4e8
        padeyes_m: [[5.0, 4.0, 2.0], [-5.0, 4.0, 2.0]]
    # 100 t SWL anywhere across the span.
    control:
      load_chart:
        radius_m: [0, 30]
        capacity_kg: [100000, 100000]
    payload: block

payloads:
  - id: block
    shape: {type: box, size_m: [12.0, 10.0, 4.0]}
    mass_kg: 150000
    # On the quay under the trolleys, its centre of gravity at mid-span (the padeyes of the upper
    # trolley's slings 2 m to its -y side, the lower's 4 m to its +y side); z left out: its
    # bottom on the quay's top (z = 3 m), its centre at z = 5 m.
    initial: {on: quay, position_m: [0.0, 0.0]}

# Contacts on (the default, with the default restitution 0.2 and friction 0.3): the block and the
# quay, a ground box of the world from its top at the rails' level (z = 3 m) down to 7 m below
# the still water level, 240 m along the rails (their 200 m and the portal's overhang) and 80 m
# across (the legs at y = +-30 m). No seabed (deep water).
contacts:
  ground:
    - {id: quay, center_m: [0.0, 0.0, -2.0], size_m: [240.0, 80.0, 10.0]}
