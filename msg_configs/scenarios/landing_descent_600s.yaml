# A 600 s landing-like open-loop run with events, for the accuracy test and the
# DT / RK4 / DOP853 benchmark (test/test_simulation_accuracy.py, bench/landing.py).
#
# A slow descent from 200 m, side pair swivelling from 60 deg to 90 deg at the

# from 30 % to 33 %, light Dryden turbulence and a 1-cosine downdraft; 60 kg of
# the ballast locker drop when the CV descends through 120 m (an altitude event
# located on the series), after which the ship, now 240 kg heavy against about
# 2.4 kN of upward thrust, climbs slowly. The run ends at 600 s in the air.
# One tick per second: the commands are constant and the wind is linear in time
# over each tick (turbulence sampled at the same 1 s).
name: landing_descent_600s
vehicle: zeppelin_nt.yaml
description: "600 s open-loop descent with turbulence, a gust and a ballast drop at 120 m"
initial:
  altitude: {value: 200, unit: m}
  airspeed: {value: 5, unit: m/s}
  vertical_speed: {value: 0, unit: m/s}
  pitch: {value: 0, unit: deg}
  pitch_rate: {value: 0, unit: deg/s}
  side_swivel: {value: 60, unit: deg}
  rear_swivel: {value: 0, unit: deg}
  side_lever: {value: 0.30, unit: "1"}
  rear_lever: {value: 0.0, unit: "1"}
  static_heaviness: {value: 300, unit: kg}
landing:
  target_distance: {value: 1000, unit: m}
  landing_time: {value: 600, unit: s}
wind:
  mean_speed: {value: 3, unit: m/s}
  direction: head
  turbulence: light
  sample_interval: {value: 1.0, unit: s}
  min_airspeed: {value: 1.5, unit: m/s}
  seed: 7
  gusts:
    - {start: {value: 30, unit: s}, ramp: {value: 5, unit: s},
       amplitude: {value: 1.0, unit: m/s}, axis: w, shape: full}
ballast_drop:
  trigger: altitude
  tank: locker
  mass: {value: 150, unit: kg}
  altitude: {value: 120, unit: m}
actuator_limits:
  side_swivel_min: {value: 0, unit: deg}
  side_swivel_max: {value: 120, unit: deg}
  rear_swivel_min: {value: 0, unit: deg}
  rear_swivel_max: {value: 90, unit: deg}
  swivel_rate: {value: 5, unit: deg/s}
  lever_min: {value: -0.5, unit: "1"}
  lever_max: {value: 1.0, unit: "1"}
  elevator: {value: 20, unit: deg}
touchdown_limits:
  max_sink_rate: {value: 0.5, unit: m/s}
  max_along_track_error: {value: 5, unit: m}
  max_ground_speed: {value: 1.0, unit: m/s}
  max_pitch: {value: 5, unit: deg}
control_rate_hz: 1
max_time: {value: 600, unit: s}
open_loop:
  side_swivel: {value: 90, unit: deg}
  side_lever: {value: 0.33, unit: "1"}
  rear_swivel: {value: 0, unit: deg}
  rear_lever: {value: 0, unit: "1"}
  elevator: {value: 0, unit: deg}
