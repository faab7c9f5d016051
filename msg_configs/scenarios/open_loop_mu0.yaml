# The seed paper's open-loop landing variant with the elevator fixed:
# thrust vector held horizontal (mu = 0), side pair at 12 %, elevator fixed at 10 deg
# (trailing edge down, nose down). Start, target and wind as default_landing.yaml (see
# its comments); the swivel moves from its initial 70 deg at the 5 deg/s rate limit.
#
# Thrust settings (tuned so that both variants are landing-like descents toward the
# ground, as in the paper's figure of altitude against distance): with the thrust
# vector horizontal nothing carries the 300 kg heaviness (2.9 kN) but hull lift, and
# the ship is pitch-unstable at speed (the forward thrust 3.5 m below the CV and the
# Munk moment pitch it up, the hull lift then makes it climb): at 20-30 % it climbs
# away to 300-900 m. At 12 % (0.9 kN forward, about 9 m/s airspeed) with the elevator
# 10 deg nose down it glides down from its initial 120 m (after a small rise to
# 128 m while the swivel and the engines settle) and touches down at about 370 s,
# about 1.9 km along the track: beyond the 1 km set distance (the open loop cannot
# aim), at about 0.5 m/s sink and 4.5 m/s ground speed.
#
name: open_loop_mu0
vehicle: zeppelin_nt.yaml            # relative to msg_configs/
description: "The paper's open-loop variant: thrust vector held horizontal (mu = 0), side pair at 12 % forward, elevator fixed at 10 deg"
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
  side_swivel: {value: 0, unit: deg}
  side_lever: {value: 0.12, unit: "1"}
  rear_swivel: {value: 0, unit: deg}
  rear_lever: {value: 0, unit: "1"}
  elevator: {value: 10, unit: deg, note: "fixed, trailing edge down (nose down)"}
