# Conventional landing controller (airship_dt_control.synthesis.baseline): the baseline the
# DT controller is compared with, on the same vehicle, scenarios and actuator limits.
#
# A glide-path tracker: a reference path (along-track position and CV altitude as functions
# of time) from the start state to a hover over the target, ending in a slow final descent;
# cascaded outer loops (position P -> velocity PI) for the along-track and vertical axes
# give the earth-axes force wanted from the engines; a PID pitch loop gives the pitch
# moment; an allocation spreads force and moment over side thrust vector (magnitude and
# swivel, as the real NT lands), rear engine (swivelled down) and elevator.
#
# Frames: earth x_E along the approach track, altitude h = -z_E of the centre of volume
# (CV) above the field; body FRD at the CV. Every number is {value, unit[, note]} and is
# converted to SI on load (airship_sim.config). A loop is given by its closed-loop natural
# frequency omega [rad/s] and damping zeta [1] (second order, before the integral) and
# the integral time T_i [s] (0: no integral): velocity gain k_v = 2 zeta omega, position
# gain k_p = omega / (2 zeta) (so s^2 + k_v s + k_v k_p has omega and zeta).
reference:
  hover_lead_time: {value: 5, unit: s,
                    note: "the along-track reference reaches the target this long before the
                           final descent starts"}
  hover_clearance: {value: 2.0, unit: m,
                    note: "height of the lowest gear point above the field when the final
                           descent starts (level attitude)"}
  final_descent_rate: {value: 0.2, unit: m/s,
                       note: "constant sink of the final descent, through the touchdown"}
  pitch: {value: 0, unit: deg, note: "pitch attitude set (hover, touchdown)"}
  path_pitch_gain: {value: 1.0, unit: "1",
                    note: "times the reference flight-path angle through the air, added to
                           the set pitch: nose down on the descent, so the angle of attack
                           and the hull's destabilising Munk moment and lift stay small"}
  path_pitch_speed: {value: 4, unit: m/s,
                     note: "the path pitch fades out below this reference ground speed"}
  max_path_pitch: {value: 8, unit: deg}
  braking_force: {value: 600, unit: N,
                  note: "the along-track reference asks at most this braking force beyond the
                         hull drag (the side pair at 120 deg gives about 1.7 kN back while it
                         carries the heaviness); else it is stretched in time and the
                         touchdown comes later than the scenario's landing time"}
along_track:
  natural_frequency: {value: 0.12, unit: rad/s}
  damping: {value: 1.0, unit: "1"}
  integral_time: {value: 40, unit: s}
  integral_limit: {value: 1.0, unit: m/s, note: "clamp of the integral's velocity share"}
  max_speed_correction: {value: 2.0, unit: m/s,
                         note: "clamp of the position loop's ground-speed correction"}
  max_force: {value: 3500, unit: N, note: "the largest along-track engine force asked for"}
vertical:
  natural_frequency: {value: 0.12, unit: rad/s,
                      note: "low: vertical gusts carry the ship and saturate a faster loop"}
  damping: {value: 1.0, unit: "1"}
  integral_time: {value: 20, unit: s}
  integral_limit: {value: 0.5, unit: m/s}
  max_speed_correction: {value: 0.6, unit: m/s}
  max_force: {value: 7000, unit: N, note: "the largest upward engine force asked for"}
  min_force: {value: -3000, unit: N, note: "the most downward engine force asked for"}
  flare_rate: {value: 0.1, unit: rad/s,
               note: "sink limit near the field: final_descent_rate + flare_rate * gear height"}
pitch:
  natural_frequency: {value: 0.35, unit: rad/s}
  damping: {value: 0.9, unit: "1"}
  integral_time: {value: 15, unit: s}
  integral_limit: {value: 5, unit: deg, note: "clamp of the integral, as a pitch error"}
allocation:
  rear_swivel: {value: 90, unit: deg, note: "rear engine swivelled down: thrust up, pitch lever"}
  min_rear_lever_arm: {value: 10, unit: m,
                       note: "the rear engine takes pitch moment only when its arm about the
                              side pair (it grows as the swivel turns down) exceeds this"}
  min_side_force: {value: 300, unit: N,
                   note: "the side pair switches between forward and reversed thrust only
                          for a wanted force above this"}
  branch_hysteresis: {value: 20, unit: deg,
                      note: "reversed thrust (e.g. braking at a small swivel angle) is taken
                             when its direction is this much nearer the swivel range"}
  swivel_rate_margin: {value: 0.9, unit: "1",
                       note: "commands move at most this fraction of the 5 deg/s rate (the
                              servo's first-order lag included)"}
  swivel_range_margin: {value: 1, unit: deg,
                        note: "commands stay this far inside the swivel ranges (0-120 deg
                               side, 0-90 deg rear)"}
  lever_margin: {value: 0.98, unit: "1", note: "fraction of the lever range used"}
  elevator_margin: {value: 0.9, unit: "1", note: "fraction of the elevator range used"}
  force_weight_horizontal: {value: 0.3, unit: "1",
                            note: "weight of the along-track force against the vertical one
                                   when the side thrust vector cannot give both"}
  air_data_time_constant: {value: 1.0, unit: s,
                           note: "low-pass of the measured wind used for the airspeed"}
  swivel_filter_time_constant: {value: 5, unit: s,
                                note: "the swivel target follows the side pair's wanted force
                                       low-passed with this; the lever takes the fast part"}
  gust_feedforward: {value: 1.0, unit: "1",
                     note: "share of the gust's push (rho V + A) a_g the engines cancel"}
