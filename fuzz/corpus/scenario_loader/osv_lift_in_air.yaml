# liftsim default scenario: step 2 of an offshore lift ("lifting in the air").
# A 50 t box hangs on 20 m of wire from the boom tip of an offshore supply vessel's crane,
# swung out over the starboard side, ready for pendulum, offlead and sidelead training.
# Format: docs/scenarios.md. Check a change with `liftsim validate scenarios/osv_lift_in_air.yaml`.
liftsim_scenario: 1
name: osv_lift_in_air
description: >-
  OSV (82.8 m x 19.2 m, box hull) with a 30 m boom crane on the aft deck near the starboard side;
  a 50 t, 4 m x 4 m x 2 m box hangs on 20 m of 64 mm wire rope, 6.7 m clear of the ship's side.

# Fixed-step integration. 1 ms resolves the stiffest mode well: the payload bouncing on the wire
# at min_paid_out_m (sqrt(EA / (2 m * 50 t)) = 51 rad/s, a 0.12 s period, omega dt = 0.05).
simulation:
  dt_s: 0.001
  gravity_mps2: 9.80665

environment:
  water_density_kgpm3: 1025  # sea water

vessels:
  # Main dimensions of the MSS "supply" OSV (/work/shared/data/hydro/README.md, supply_osv):
  # Lpp 82.8 m, B 19.2 m, T 6.0 m, VCG 7.3 m above keel, r44/r55/r66 = 6.72/20.7/20.7 m.
  # As a box it displaces rho L B T = 9777 t (the real hull, block coefficient about 0.65,
  # 6360 t) and its box GMt is 0.82 m (the real 2.14 m): it heels more under a load at outreach.
  - id: osv
    hull: {type: box, length_m: 82.8, beam_m: 19.2, draft_m: 6.0, depth_m: 8.0}  # deck at z = 2 m
    cog_m: [0.0, 0.0, 1.3]  # VCG 7.3 m above keel = 1.3 m above the waterline; midship, centreline
    # GMt and GMl of the real vessel (supply.hyd): its waterplane is finer than the box's, so the
    # box formulas would give GMt 0.82 m and heel it far too much under a hung load.
    metacentric_height_m: [2.144, 103.6]
    radii_of_gyration_m: [6.72, 20.7, 20.7]  # about G
    damping_ratio: [0.05, 0.05, 0.05, 0.05, 0.05, 0.05]  # fraction of critical, per DOF
    # Soft station keeping (a DP-like restoring): surge, sway and yaw natural periods of about
    # 100 s with the box added mass: k = (2 pi / 100 s)^2 (M + A) for each DOF,
    # surge (9.78e6 + 0.49e6) kg, sway (9.78e6 + 4.80e6) kg, yaw (4.19e9 + 2.74e9) kg m^2.
    mooring: {surge_Npm: 4.0e4, sway_Npm: 5.8e4, yaw_Nmprad: 2.7e7}

cranes:
  # A knuckle-less (single-boom) offshore pedestal crane on the aft deck, 6.5 m to starboard of the
  # centreline (3.1 m inboard of the side). Base frame C on the deck, x forward at slew 0.
  - id: main
    vessel: osv
    base: {position_m: [-30.0, -6.5, 2.0], yaw_deg: 0.0}
    boom_foot_m: [1.5, 0.0, 4.0]  # boom heel pin on the crane house, 4 m above the deck
    boom_length_m: 30.0
    # Slewing ring without end stops (min_deg/max_deg left out). -90 deg: boom over the starboard
    # side. 6 deg/s is 1 rpm, typical of offshore cranes.
    slew: {initial_deg: -90, max_speed_degps: 6, max_accel_degps2: 3}
    # At 70 deg the tip is 11.8 m from the slew axis, 18.3 m from the centreline and 34.2 m above
    # the waterline; the payload hangs 6.7 m clear of the ship's side with its bottom 12 m above
    # the sea.
    luff: {initial_deg: 70, min_deg: 10, max_deg: 80, max_speed_degps: 3, max_accel_degps2: 3}
    # The crane's own 145 t (1.5 % of the vessel's 9777 t, which includes it as it starts: slewed
    # out with the boom at 70 deg). The machinery house (winches, power pack, cabin) carries the
    # boom heel pin at its front top; the counterweight hangs off its back; the 30 m box-section
    # boom weighs 1.5 t/m. Centres in C at slew 0 (they slew with the house).
    structure:
      house: {mass_kg: 60000, size_m: [7.0, 5.0, 4.5], center_m: [-0.5, 0.0, 2.25]}
      counterweight: {mass_kg: 40000, size_m: [2.0, 4.5, 3.0], center_m: [-5.0, 0.0, 2.5]}
      boom: {mass_kg: 45000, width_m: 2.0, depth_m: 2.5}
    # Main hoist, single fall: 30 m/min.
    hoist:
      initial_paid_out_m: 20
      min_paid_out_m: 2
      max_paid_out_m: 200
      max_speed_mps: 0.5
      max_accel_mps2: 0.5
    # 64 mm compacted, rotation-resistant offshore crane rope (35xK7 class): metallic area about
    # 0.63 d^2 = 2.6e-3 m^2, rope modulus about 100 GPa (well below steel's 200 GPa: the strands
    # straighten), EA = 2.6e8 N. 20 m of it under the 50 t load: EA/L = 1.3e7 N/m, static stretch
    # 3.8 cm, payload heave period 0.39 s. ca_Ns defaults to 0.02 s * EA (strain-rate damping).
    wire: {ea_N: 2.6e8}
    payload: box1

payloads:
  # A 50 t box, 4 m x 4 m x 2 m (1563 kg/m^3 mean density: a filled equipment skid), lifted at its
  # top centre (the default attachment).
  - id: box1
    shape: {type: box, size_m: [4.0, 4.0, 2.0]}
    mass_kg: 50000
    attachment_m: [0.0, 0.0, 1.0]  # in L (origin at the CoG): top centre
