# Turbulent landing of the Zeppelin NT: the default landing plus light Dryden
# turbulence, a 1-cosine downdraft and a ballast drop (airship_sim.scenario).
#
#
# Frames: earth x_E along the approach track from the start of the landing, z_E
# down; altitude of the centre of volume (CV) above the field. Every number is
# {value, unit[, source, note]} and is converted to SI on load.
#
# Why these numbers (docs/physics.md "Landing, as the seed paper frames it": approach
# into wind at low airspeed, 20-40 km/h, end in a hover, descend at 0.5-1.5 m/s,
# touch down below 0.5 m/s):
# - 120 m above the field at 12 m/s (43 km/h) airspeed into a 4 m/s head wind:
#   ground speed 8 m/s at the start.
# - The set distance is 1,000 m ahead. Decelerating from 8 m/s over ground to a
#   hover over the point (airspeed = the 4 m/s head wind, ground speed 0) gives
#   a mean ground speed of about 5.5 m/s, so T = 180 s.
# - The car gear is 10.45 m below the CV, so the CV descends about 110 m in
#   180 s: 0.61 m/s on average, inside the published 0.5-1.5 m/s.
# - The start is near trim: 12 m/s needs about 1.1 kN of thrust against the hull
#   drag (C_D0 0.030 on V^(2/3)), and 300 kg heavy needs about 2.9 kN upward;
#   the side pair at 70 deg and 43 % of its 7.3 kN gives both.
name: turbulent_landing
vehicle: zeppelin_nt.yaml            # relative to msg_configs/
description: "The default landing in light Dryden turbulence (W20 = 15 kt) with a 1-cosine downdraft and a 200 kg ballast drop at 40 m"
initial:
  altitude: {value: 120, unit: m}
  airspeed: {value: 12, unit: m/s}
  vertical_speed: {value: 0, unit: m/s, note: "positive up"}
  pitch: {value: 0, unit: deg}
  pitch_rate: {value: 0, unit: deg/s}
  side_swivel: {value: 70, unit: deg}
  rear_swivel: {value: 0, unit: deg}
  side_lever: {value: 0.43, unit: "1"}
  rear_lever: {value: 0.0, unit: "1"}
  static_heaviness: {value: 300, unit: kg, source: "docs/physics.md: 300 kg heavy (400 allowed)"}
landing:
  target_distance: {value: 1000, unit: m, note: "along-track set distance of the CV"}
  landing_time: {value: 180, unit: s}
  segment_boundaries: {value: [60, 120, 160], unit: s,
                       note: "approach, deceleration, hover and final descent"}
wind:
  mean_speed: {value: 4, unit: m/s}
  direction: head
  turbulence: light    # W20 = 15 kt (MIL-F-8785C light)
  # the Dryden field frozen in the air and carried past the 75 m hull (Taylor's
  # hypothesis), the hull feeling its area-weighted mean (airship_sim.wind): near the
  # ground L_w = h is 3-30 m and a point gust drives the whole hull with eddies that
  # cancel along it (sigma_w at touchdown 0.77 m/s as a point, 0.32 m/s as the mean);
  # "point" is docs/physics.md's point model
  gust_penetration: hull
  sample_interval: {value: 0.1, unit: s}
  min_airspeed: {value: 1.5, unit: m/s, source: "docs/physics.md: V = max(V_air, 1-2 m/s)"}
  seed: 1
  gusts:
    - {start: {value: 100, unit: s}, ramp: {value: 4, unit: s}, amplitude: {value: 1.5, unit: m/s}, axis: w, shape: full}
actuator_limits:
  side_swivel_min: {value: 0, unit: deg, source: "seed paper"}
  side_swivel_max: {value: 120, unit: deg, source: "seed paper"}
  rear_swivel_min: {value: 0, unit: deg}
  rear_swivel_max: {value: 90, unit: deg}
  swivel_rate: {value: 5, unit: deg/s, source: "seed paper"}
  lever_min: {value: -0.5, unit: "1", source: "seed paper: -50 % reversible"}
  lever_max: {value: 1.0, unit: "1"}
  elevator: {value: 20, unit: deg, source: "type certificate"}
touchdown_limits:
  max_sink_rate: {value: 0.5, unit: m/s, source: "docs/physics.md: touch down below 0.5 m/s"}
  max_along_track_error: {value: 5, unit: m, source: "docs/physics.md, the landing"}
  max_ground_speed: {value: 1.0, unit: m/s, note: "ground crew catches the nose line"}
  max_pitch: {value: 5, unit: deg}
control_rate_hz: 10
max_time: {value: 400, unit: s}
# 200 kg of the main water tank (700 kg at +13.5, +8.7 m) when the CV descends
# through 40 m: the ship goes from 300 to 100 kg heavy for the last metres.
ballast_drop:
  trigger: altitude
  tank: main_tank
  mass: {value: 200, unit: kg}
  altitude: {value: 40, unit: m}
