# Short landing for the ROS integration tests (a few hundred ticks): the default landing
# shortened (20 m up, 60 m to go, T = 30 s). Same vehicle, limits and touchdown limits.
name: short_landing
vehicle: zeppelin_nt.yaml            # relative to msg_configs/
description: "Short test landing: from 20 m at 6 m/s into a 4 m/s head wind, 60 m ahead in 30 s"
initial:
  altitude: {value: 20, unit: m}
  airspeed: {value: 6, unit: m/s}
  vertical_speed: {value: 0, unit: m/s, note: "positive up"}
  pitch: {value: 0, unit: deg}
  pitch_rate: {value: 0, unit: deg/s}
  side_swivel: {value: 70, unit: deg}
  rear_swivel: {value: 0, unit: deg}
  side_lever: {value: 0.43, unit: "1"}
  rear_lever: {value: 0.0, unit: "1"}
  static_heaviness: {value: 300, unit: kg, source: "docs/physics.md: 300 kg heavy (400 allowed)"}
landing:
  target_distance: {value: 60, unit: m, note: "along-track set distance of the CV"}
  landing_time: {value: 30, unit: s}
  segment_boundaries: {value: [10, 20, 25], unit: s,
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
max_time: {value: 120, unit: s}
