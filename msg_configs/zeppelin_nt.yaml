# Zeppelin NT-class airship (LZ N07 type), longitudinal-plane model data.
#
# The reference is docs/physics.md (parameter table with sources); the
# seed paper is "Application of differential transformations for the modeling
# motion of aerostatic vehicles ..." (8,225 m^3 envelope).
#
# Scheme: every number is a mapping {value, unit, source[, note]}; a vector is
# {value: [x, z], unit, source}; a table is {x_unit, y_unit, points, source}.
# Units are converted to SI on load (airship_sim/config.py, UNITS, lists the
# accepted ones: m, km, ft, kg, kg m^2, m^2, m^3, m^5, deg, rad, deg/s, N, kN,
# kW, hp, s, m/s, km/h, kt, ... ; "1" is dimensionless). Loader:
# airship_sim.vehicle.load_vehicle.
#
# Frames: body axes x forward, z down (FRD), origin at the centre of volume
# (CV), which is also the centre of buoyancy (CB) and stays fixed when ballast
# drops. Positions [x, z] are in body axes relative to the CV.
name: "Zeppelin NT (8,225 m^3 envelope, seed paper)"

hull:
  length: {value: 75.1, unit: m, source: "type certificate data"}
  max_diameter: {value: 14.2, unit: m, source: "type certificate data"}
  span_with_fins: {value: 19.5, unit: m, source: "type certificate data; seed paper"}
  envelope_volume: {value: 8225, unit: m^3, source: "seed paper",
                    note: "type certificate: 8,425-8,450 m^3"}
  cb_from_nose: {value: 34.15, unit: m, source: "type certificate data",
                 note: "the fitted profile below is symmetric about the CV; used only for
                        reference (gear and fin stations are given from the CB)"}
  profile_exponent: {value: 2.25, unit: "1",
                     source: "docs/physics.md: fitted profile r^2 = R^2 (1 - |xi/a|^n), a = L/2"}
  lamb_k1: {value: 0.055, unit: "1", source: "Lamb factor, fineness ratio 5.3 (docs/physics.md)"}
  lamb_k2: {value: 0.902, unit: "1", source: "Lamb factor, fineness ratio 5.3 (docs/physics.md)"}
  lamb_k_pitch: {value: 0.720, unit: "1", source: "Lamb factor k', fineness 5.3 (docs/physics.md)"}
  potential_i1: {value: 44.8, unit: m^2, source: "docs/physics.md, computed from the fitted profile"}
  potential_i3: {value: 6549, unit: m^3, source: "docs/physics.md, computed from the fitted profile"}
  volume_second_moment: {value: 2.53e+6, unit: m^5, source: "docs/physics.md, computed (I_V)"}
  axial_drag_coefficient: {value: 0.030, unit: "1",
                           source: "retuned here to 125-127 km/h top speed with the thrust
                                    table below (docs/physics.md gives 0.027, tuned to 125 km/h)",
                           note: "with 0.027 and the docs/physics.md thrust table (3 engines at
                                  full lever) the top speed is 132.5 km/h; 0.027 implies
                                  about 2.75 kN per engine at 35 m/s (propeller efficiency
                                  0.65 at 147 kW), the table gives 3.13 kN. The model has
                                  no fin, car or engine parasite drag term, so C_D0 on
                                  V^(2/3) carries the whole ship's drag."}
  crossflow_drag_coefficient: {value: 0.5, unit: "1",
                               source: "docs/physics.md estimate of eta C_DC (2.8 m/s free descent)"}
  crossflow_gauss_points: 6    # Gauss-Legendre points of the cross-flow integral (a count)

mass:
  total_mass: {value: 10376, unit: kg, source: "docs/physics.md estimate (rho0 V + 300 kg heavy)"}
  static_heaviness: {value: 300, unit: kg,
                     source: "docs/physics.md: 300 kg heavy (400 kg allowed at landing)"}
  cg: {value: [0.0, 4.0], unit: m,
       source: "docs/physics.md estimate: x_G 0 (range +-0.75), z_G 4.0 below CV (3.0-4.5)"}
  pitch_inertia_cg: {value: 4.0e+6, unit: kg m^2,
                     source: "docs/physics.md estimate I_yG (range 3.3-4.4e6)"}

fins:
  lift_slope_area: {value: 120, unit: m^2/rad,
                    source: "docs/physics.md: (C_La S eta) fins, DATCOM-style tables"}
  crossflow_drag_area: {value: 94.5, unit: m^2, source: "docs/physics.md estimate: 1.5 x 63 m^2"}
  arm: {value: 29.0, unit: m, source: "docs/physics.md: fin mass station, aft of the CV"}
  elevator_effectiveness: {value: 24, unit: m^2/rad, source: "docs/physics.md: (C_Ld S) elevator"}
  elevator_limit: {value: 20, unit: deg, source: "type certificate limit (docs/physics.md)"}

propulsion:
  side_engines: 2              # engines of the side pair (a count; they act together)
  side_position: {value: [8.65, 3.5], unit: m, source: "docs/physics.md model data"}
  rear_position: {value: [-40.75, 0.0], unit: m,
                  source: "docs/physics.md model data (x); z on the hull axis, an estimate"}
  engine_power: {value: 147, unit: kW, source: "seed paper, type data: 3 x 200 hp"}
  propeller_diameter: {value: 2.7, unit: m, source: "type data"}
  max_thrust_per_engine:
    x_unit: m/s
    y_unit: kN
    source: "docs/physics.md: full-lever thrust of one engine, independent simulator's model"
    points: [[0, 3.6], [10, 3.67], [20, 3.67], [30, 3.32], [36, 3.09]]
  thrust_fit_degree: 2          # polynomial degree of the fit of the table in airspeed
  thrust_min_fraction: {value: -0.5, unit: "1",
                        source: "seed paper: reversible, -50 % of the rated thrust"}
  thrust_max_fraction: {value: 1.0, unit: "1", source: "seed paper"}
  engine_time_constant: {value: 1.5, unit: s, source: "docs/physics.md: about 1.5 s, an estimate"}
  side_swivel_min: {value: 0, unit: deg, source: "seed paper (0 = thrust forward)"}
  side_swivel_max: {value: 120, unit: deg, source: "seed paper; JSBSim ZLT-NT"}
  rear_swivel_min: {value: 0, unit: deg, source: "seed paper (0 = aft pusher)"}
  rear_swivel_max: {value: 90, unit: deg, source: "seed paper (90 = thrusting up)"}
  swivel_rate_limit: {value: 5, unit: deg/s, source: "seed paper"}
  swivel_time_constant: {value: 0.5, unit: s,
                         source: "estimate: servo time constant inside the rate limit"}

ballast:
  main_tank:
    mass: {value: 700, unit: kg, source: "docs/physics.md water ballast"}
    position: {value: [13.5, 8.7], unit: m, source: "docs/physics.md station; z estimated"}
  locker:
    mass: {value: 200, unit: kg, source: "docs/physics.md ballast locker"}
    position: {value: [12.2, 8.7], unit: m, source: "docs/physics.md station; z estimated"}

landing_gear:
  car_gear: {value: [14.15, 10.45], unit: m, source: "JSBSim ZLT-NT model data (docs/physics.md)"}
  rear_gear: {value: [-24.85, 7.65], unit: m, source: "JSBSim ZLT-NT model data (docs/physics.md)"}

numerics:
  airspeed_regularisation: {value: 0.05, unit: m/s,
                            source: "model choice: V_r = sqrt(u_r^2 + w_r^2 + v_eps^2) > 0"}
