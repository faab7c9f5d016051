# The seed paper's open-loop landing variant with the elevator fixed:
# thrust vector held down (mu = 90 deg, thrusting up), side pair at 25 %, elevator
# fixed at 0. Start, target and wind as default_landing.yaml (see its comments); the
# swivel moves from its initial 70 deg at the 5 deg/s rate limit.
#
# Thrust setting (tuned so that both variants are landing-like descents toward the
# ground, as in the paper's figure): 25 % of the pair's 7.3 kN is 1.8 kN up against
# the 2.9 kN heaviness; the forward thrust is gone, so the ship decelerates, rises a
# little (to about 139 m) on its initial speed and hull lift, then sinks at about
# 1.3 m/s and drifts back with the 4 m/s head wind, touching down at about 210 s
# some 300 m along the track: short of the 1 km set distance. (At 35 % it hovers
# and drifts back behind the start before it comes down.)
#
name: open_loop_mu90
vehicle: zeppelin_nt.yaml            # relative to msg_configs/
description: "The paper's open-loop variant: thrust vector held down (mu = 90 deg, thrusting up), side pair at 25 %, elevator fixed at 0"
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
max_time: {value: 600, unit: s}
open_loop:
  side_swivel: {value: 90, unit: deg}
  side_lever: {value: 0.25, unit: "1"}
  rear_swivel: {value: 0, unit: deg}
  rear_lever: {value: 0, unit: "1"}
  elevator: {value: 0, unit: deg}
