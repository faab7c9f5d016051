# The DT landing controller (airship_dt_control.synthesis.DTLandingController): the cost
# weights of eq. 6, the touchdown aim of eq. 12 and the solver settings of eqs. 12-13.
# Loaded by airship_dt_control.synthesis.load_synthesis_config into the validated
# dataclasses SynthesisConfig and SynthesisWeights (an unknown key, a wrong unit or an
# out-of-range value is an error naming this file and the key). The program layout
# (polynomial degrees per channel) is not here: it fixes the compiled synthesis model.
#
# Every number is {value, unit[, note]} and converted to SI on load. The cost weights are
# runtime inputs of the compiled model: retuning them needs no recompilation.
weights:
  # running cost Phi per second of the horizon
  lever: {value: 0.01, unit: "1", note: "times (side lever^2 + rear lever^2)"}
  elevator: {value: 1.0, unit: "1",
             note: "times (elevator / its limit)^2; 0.01 left the problem so flat in the
                    elevator that the cold SQP did not converge"}
  swivel_rate: {value: 0.1, unit: "1", note: "times (d mu/dt / rate limit)^2"}
  pitch_rate: {value: 100, unit: "1", note: "[s^2/rad^2] times q^2"}
  pitch: {value: 0, unit: "1", note: "[1/rad^2] times theta^2 (level attitude all along)"}
  sink: {value: 1.0, unit: "1",
         note: "[s^2/m^2] times (dh/dt)^2: its minimum over a fixed descent is a steady one"}
  acceleration: {value: 100, unit: "1",
                 note: "[s^4/m^2] times (du/dt^2 + dw/dt^2): a smooth deceleration"}
  limits: {value: 100, unit: "1", note: "times the squared excess of a command over its limit"}
  # terminal part G (soft)
  terminal_ground_speed: {value: 50, unit: "1",
                          note: "[s^2/m^2] times (dx_E/dt)^2 at T, when the ground speed is
                                 not a terminal condition (the cold start's soft stage)"}
  terminal_pitch_rate: {value: 2000, unit: "1", note: "[s^2/rad^2] times q^2 at T"}
  # the touchdown of S(A) = 0
  touchdown_sink_rate: {value: 0.05, unit: m/s, note: "v_touchdown: dh/dt(T) = -v_touchdown"}
  touchdown_aim_depth: {value: 0.1, unit: m,
                        note: "the gear aims this far below the ground at T, so that the
                               contact comes about 2 s before T, not a near miss after it"}
planning_tol: {value: 1.0e-9, unit: "1", note: "tolerance of the planning propagations"}
time_scale_fraction: {value: 0.3333333333333333, unit: "1",
                      note: "t_ref = fraction x landing time T: sigma = (T - t)/t_ref starts
                             at 3 whatever T (0: the layout's own t_ref)"}
max_iterations: 4                  # per cycle when real_time_iteration is false
first_max_iterations: 40           # per phase of a cold start
constraint_tol: {value: 1.0e-8, unit: "1", note: "||S||_inf at convergence [m, m/s, rad]"}
optimality_tol: {value: 1.0e-3, unit: "1", note: "||dL/dA||_inf at convergence [cost units]"}
terminal_floor: {value: 12, unit: s, note: "horizon at which the touchdown time is frozen"}
terminal_hold: {value: 3, unit: s, note: "last part of the horizon flown without re-solving"}
overrun_grace: {value: 10, unit: s,
                note: "with final_descent_rate 0: after T without touchdown, the program's
                       final commands held this long before a new terminal phase is planned"}
final_descent_rate: {value: 0.25, unit: m/s,
                     note: "the final descent's largest sink rate (below final_descent_height
                            or after T without touchdown; the program's final commands, held,
                            flew 9 of 50 light-turbulence landings up and away); 0: off"}
final_descent_time_constant: {value: 2, unit: s, note: "of its sink-rate loop"}
final_descent_pitch_frequency: {value: 0.35, unit: rad/s,
                                note: "its pitch hold on the rear engine: the pitch pendulum
                                       (25 s free) placed at this frequency"}
final_descent_pitch_damping: {value: 0.9, unit: "1"}
# the final descent takes over for good once the lowest gear is below this height (after
# the ballast drop): in light turbulence the program alone met the ground before T in 29
# of 50 landings, none below 0.5 m/s; handed over at 6 m, 49 of 50 touch down below
# 0.5 m/s with the settings below, 50 of 50 with the pitch guard (an earlier law: 3 m 35
# of 46, 10 m 5 runs without touchdown)
final_descent_height: {value: 6, unit: m, note: "0: the final descent only after T"}
# ... or, sinking at v, below v lag + v^2 / (2 x stop_deceleration) + stop_margin, lag the
# engines' time constant (zeppelin_nt.yaml): the height in which the final descent can
# still stop the sink (0: off)
final_descent_stop_deceleration: {value: 0.3, unit: m/s^2}
final_descent_stop_margin: {value: 1.0, unit: m}
final_descent_pitch_guard: {value: 8, unit: deg,
                            note: "in the terminal phase a pitch beyond this hands the ship
                                   to the final descent at any height (0: off). Light
                                   turbulence, 50 seeds: sink <= 0.5 49 -> 50, within 5 m
                                   22 -> 24, within all limits 15 -> 18"}
final_descent_pitch_lead: {value: 2, unit: s,
                           note: "the guard acts on the pitch this far ahead, theta + q lead
                                  (a slam in progress: light seed 58 touched down at 1.27 m/s
                                  and -15 deg with 0 s, at 0.13 m/s with 2 s)"}
# its sink reference (airship_dt_control.synthesis.descent.sink_reference): the envelope
# min(final_descent_rate, touch_rate + slope x gear height) within the capture radius of the
# set distance, elsewhere timed so that the gear meets the ground as the ship reaches it
final_descent_touch_rate: {value: 0.06, unit: m/s}
final_descent_slope: {value: 0.04, unit: 1/s}
final_descent_hover_height: {value: 1.5, unit: m,
                             note: "off the set distance it waits at this gear height"}
final_descent_hover_time_constant: {value: 5, unit: s,
                                    note: "set lower by a gust, it climbs back to the hover
                                           height (before: it held the height it was at, and
                                           each gust and timed drop set it lower)"}
final_descent_climb_rate: {value: 0.3, unit: m/s}
final_descent_catch_rate: {value: 0.3, unit: m/s,
                           note: "the largest sink of the drop from there, timed to meet
                                  the ground as the ship passes the set distance"}
final_descent_catch_window: {value: 10, unit: s,
                             note: "the timed drop begins at most this long before the ship
                                    reaches the set distance (before: at any distance, and a
                                    ship 80 m off crept down to the ground)"}
final_descent_capture: {value: 4, unit: m}
final_descent_capture_lead: {value: 1, unit: "1",
                             note: "a ship leaving the set distance is captured on the
                                    along-track error predicted at touchdown, the error now +
                                    lead x ground speed x the envelope's time to the ground:
                                    it does not begin a descent that would end outside the
                                    radius. Light seeds 0-49 (scratch ana.py, sink / 5 m /
                                    all limits): 0 50/44/20, 0.5 and 1 50/44/23; the lead on
                                    closing ships too: 0.5 50/41/25, 1 50/37/24"}
final_descent_pass_margin: {value: 2, unit: m,
                            note: "a ship moving through the capture radius sinks at least
                                   pass weight x the rate that meets the ground this far
                                   inside the radius' far edge, when that rate is at most the
                                   envelope or the catch rate (light seeds 0-49 / 50-99,
                                   scratch anab.py, within 5 m: off 46/46, 1 m 47/46 with a
                                   sink of 0.47 m/s, 2 m 47/47, 3 m 45/47)"}
final_descent_pass_weight: {value: 0, unit: "1",
                            note: "in still air none: the position loop holds the ship over
                                   the point (with 1 the short calm landing touched down at
                                   0.16 m/s instead of 0.075)"}
final_descent_commit_height: {value: 0.3, unit: m,
                              note: "the gear once below it within the capture radius, the
                                     envelope to the ground wherever the ship drifts (light
                                     seeds 3 and 42 left the radius 8-12 cm up, climbed
                                     back to the hover height and ended 113-150 m off)"}
# in gusts the envelope is faster and the capture radius wider: the descent's last metres
# are flown in fewer seconds, in which the ship drifts less with the air. The calm values
# above are blended towards these in proportion to the rms of the measured wind's deviations
# from its running mean (over the gust window) divided by the gust reference, wholly at and
# above it; in still air the calm values alone (the calm touchdown at most 0.1 m/s)
final_descent_gusty_rate: {value: 0.4, unit: m/s}
final_descent_gusty_touch_rate: {value: 0.12, unit: m/s}
final_descent_gusty_slope: {value: 0.08, unit: 1/s}
final_descent_gusty_capture: {value: 5, unit: m}
final_descent_gusty_pass_weight: {value: 1, unit: "1"}
final_descent_gust_reference: {value: 0.5, unit: m/s,
                               note: "light turbulence reads 0.5-1 m/s (the hull-mean
                                      gusts), still air 0; 0: the calm values always"}
final_descent_gust_window: {value: 30, unit: s}
final_descent_patience: {value: 200, unit: s,
                         note: "then the envelope wherever the ship is (without it, 8 of 50
                                light landings hovered on to the time limit). Light seeds
                                0-49 with the wait and envelope above: 120 s 31 within 5 m,
                                200 s 38"}
final_descent_patience_catch_window: {value: 40, unit: s,
                                      note: "after the patience, a ship closing on the set
                                             distance within this long is timed to meet the
                                             ground there (as the catch, from any height);
                                             light seeds 0-49 / 50-99 (scratch anab.py,
                                             within 5 m) with the pass timing: 10 s 47/47,
                                             40 s 49/48 (seeds 2, 46, 95 had ended on the
                                             envelope 5.6, 24.5 and 16.5 m off)"}
final_descent_position_frequency: {value: 0.125, unit: rad/s,
                                   note: "along-track loop, damping 1; 0.25 limit-cycles
                                          with the rate-limited swivel in calm air"}
final_descent_capture_frequency: {value: 0.3, unit: rad/s,
                                  note: "within the capture radius: the calm landing's last
                                         metres (0.125 left it 1.5 m short)"}
final_descent_speed_cap: {value: 1.0, unit: m/s}
final_descent_braking: {value: 0.03, unit: m/s^2,
                        note: "the speed command stays below sqrt(2 x this x distance): after
                               the drop the level ship brakes with about 0.16 kN"}
# lift first: the side pair's thrust line (earth axes) stays at least this far above the
# horizontal, forwards or backwards (reversed thrust when the force wanted points down); 0:
# the line of the wanted force or its opposite, whichever fits better, down to a horizontal
# push that lost the lift while the swivel slewed (light seed 98 touched down at 0.68 m/s).
# Light seeds 0-99, sink <= 0.5 m/s: 98 of 100 with the stopping lag alone, 100 with this;
# moderate 0-49: 24 -> 41 of 50 (scratch ana.py; the campaign: 99 -> 100, 22 -> 39)
final_descent_thrust_elevation: {value: 60, unit: deg}
# ... drifting away from the set distance more than far_distance off (and not committed):
# this elevation instead, cot 40 / cot 60 = 2.1 times the along-track force for the same
# lift. Light seeds 0-49 / 50-99 (scratch ana.py, within 5 m): 46 -> 47 and 43 -> 46, the
# largest sink 0.37-0.38 m/s; also while closing: 47 and 45, sinks up to 0.47 m/s
final_descent_far_thrust_elevation: {value: 40, unit: deg}
final_descent_far_distance: {value: 15, unit: m}
# the sink-rate envelope near the ground: the side pair corrects a sink beyond
# flare_sink_rate + flare_rate x gear height at once (the plan knows no ground)
flare_time_constant: {value: 3, unit: s,
                      note: "0: off. Light turbulence, 50 seeds: sink <= 0.5 22 -> 32 %,
                             mean pitch 5.3 -> 3.7 deg; 1.5 s gave 34 % but 4.6 deg"}
flare_sink_rate: {value: 0.25, unit: m/s}
flare_rate: {value: 0.1, unit: 1/s, note: "0.05 (a tighter envelope) gave 26 %"}
regularisation: {value: 1.0e-8, unit: "1", note: "added to the KKT Hessian's diagonal"}
max_step: {value: 0.5, unit: "1", note: "largest change of a command in one step [rad or 1]"}
line_search_trials: 6
cold_start_homotopy: true
limit_excess_tolerance: {value: 0.05, unit: "1",
                         note: "a cold solution leaving the limits by more [rad or 1] is solved
                                again through a soft ground speed"}
second_order_corrections: 2
hessian_refresh: 10
hessian_floor: {value: 1.0e-6, unit: "1"}
hessian_step: {value: 1.0e-5, unit: "1"}
hard_ground_speed: true
level_pitch: true
real_time_iteration: true
step_fraction: {value: 1.0, unit: "1"}
rti_gradient_weight: {value: 0.0, unit: "1",
                      note: "0: a real-time iteration is the least change of the program that
                             restores S(A) = 0 (0.02 and more excite large excursions of S)"}
rti_anchor: true
tracking_tol: {value: 1.0e-2, unit: "1", note: "||S||_inf of a cycle reported TRACKING"}
resolve_period: {value: 0, unit: s, note: "0: a real-time iteration every control cycle"}
pitch_stabiliser_frequency: {value: 0, unit: rad/s,
                             note: "the pitch pendulum (25 s free) placed at this frequency
                                    by the rear engine: lever + k_theta theta + k_q q, in the
                                    plan and in the commands (0: off). 0.35 halved the pitch
                                    at touchdown in light turbulence on 4 seeds but its cold
                                    start fails on the short landing (touchdown at 10 s)"}
pitch_stabiliser_damping: {value: 0.9, unit: "1"}
gust_memory: {value: 0, unit: s,
              note: "the plan's wind: the measured wind decaying to the mean over this
                     integral time (Dryden L_u / V is 17-34 s on the default landing);
                     0: the mean wind alone. 20 s made no measurable difference in light
                     turbulence and costs 40 % more per cycle (the gust slot's nodes)"}
