# Default landing of the Zeppelin NT (airship_sim.scenario.load_scenario).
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
name: default_landing
vehicle: zeppelin_nt.yaml            # relative to msg_configs/
description: "From 120 m at 12 m/s into a 4 m/s head wind to a hover over a point 1 km ahead"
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
  turbulence: none
  sample_interval: {value: 0.1, unit: s}
  min_airspeed: {value: 1.5, unit: m/s, source: "docs/physics.md: V = max(V_air, 1-2 m/s)"}
  seed: 0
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
