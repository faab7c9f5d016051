# A 600 s landing-like open-loop run whose inputs are piecewise analytic: the accuracy
# test (DT against DOP853 at rtol = atol = 1e-13) and the headline run of the landing
# benchmark (bench/landing.py, test/test_simulation.py).
#
# From 200 m at 10 m/s airspeed into a 3 m/s head wind: an approach with the side pair
# at 60 deg (the initial 70 deg swivel turns at the 5 deg/s rate limit), from 150 s a
# deceleration to a hover with the pair at 85 deg, a hover descent at about 1 m/s,
# from 450 s less thrust; a 1.5 m/s 1-cosine downdraft at 100 s (t_m 5 s) and a
# -2 m/s along-track gust at 250 s (t_m 8 s); 150 kg of the locker drop when the CV
# descends through 60 m (about 471 s, the model's event 'level', located on the
# series), and the run ends at touchdown (about 571 s, sink about 0.3 m/s) unless
# max_time comes first.
#
# Why no turbulence: the Dryden turbulence is a sampled random process and forces
# ticks at its sample interval on every integrator alike (that run is
# landing_descent_600s.yaml). Here the commands change only at the schedule's
# starts, the gusts are analytic inputs of the model (no chord per tick), the drop
# and touchdown are events: with simulate(..., ticks="segments") there are 8 ticks
# and the DT integrator takes its natural Jorba-Zou steps. With 1 s ticks
# (ticks="control") the same run agrees to about 1e-11 (test_simulation.py).
name: landing_segments_600s
vehicle: zeppelin_nt.yaml
description: "600 s landing-like open-loop run: approach, hover descent, two gusts, ballast drop at 60 m, touchdown"
initial:
  altitude: {value: 200, unit: m}
  airspeed: {value: 10, unit: m/s}
  vertical_speed: {value: 0, unit: m/s}
  pitch: {value: 0, unit: deg}
  pitch_rate: {value: 0, unit: deg/s}
  side_swivel: {value: 70, unit: deg}
  rear_swivel: {value: 0, unit: deg}
  side_lever: {value: 0.40, unit: "1"}
  rear_lever: {value: 0.0, unit: "1"}
  static_heaviness: {value: 300, unit: kg}
landing:
  target_distance: {value: 1000, unit: m}
  landing_time: {value: 600, unit: s}
  segment_boundaries: {value: [150, 300, 450], unit: s}
wind:
  mean_speed: {value: 3, unit: m/s}
  direction: head
  turbulence: none
  sample_interval: {value: 1.0, unit: s}
  min_airspeed: {value: 1.5, unit: m/s}
  seed: 7
  gusts:
    - {start: {value: 100, unit: s}, ramp: {value: 5, unit: s},
       amplitude: {value: 1.5, unit: m/s}, axis: w, shape: full}
    - {start: {value: 250, unit: s}, ramp: {value: 8, unit: s},
       amplitude: {value: -2.0, unit: m/s}, axis: u, shape: full}
ballast_drop:
  trigger: altitude
  tank: locker
  mass: {value: 150, unit: kg}
  altitude: {value: 60, unit: m}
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
  # approach: 0.9 kN forward, 1.5 kN up, elevator 12 deg nose down
  - {start: {value: 0, unit: s}, side_swivel: {value: 60, unit: deg},
     side_lever: {value: 0.22, unit: "1"}, rear_swivel: {value: 0, unit: deg},
     rear_lever: {value: 0, unit: "1"}, elevator: {value: 12, unit: deg}}
  # deceleration to a hover; thrust 5 deg forward of vertical
  - {start: {value: 150, unit: s}, side_swivel: {value: 85, unit: deg},
     side_lever: {value: 0.31, unit: "1"}, rear_swivel: {value: 0, unit: deg},
     rear_lever: {value: 0, unit: "1"}, elevator: {value: 0, unit: deg}}
  # hover descent (a segment boundary, command unchanged)
  - {start: {value: 300, unit: s}, side_swivel: {value: 85, unit: deg},
     side_lever: {value: 0.31, unit: "1"}, rear_swivel: {value: 0, unit: deg},
     rear_lever: {value: 0, unit: "1"}, elevator: {value: 0, unit: deg}}
  # final descent: less thrust, for after the ballast drop
  - {start: {value: 450, unit: s}, side_swivel: {value: 85, unit: deg},
     side_lever: {value: 0.18, unit: "1"}, rear_swivel: {value: 0, unit: deg},
     rear_lever: {value: 0, unit: "1"}, elevator: {value: 0, unit: deg}}
