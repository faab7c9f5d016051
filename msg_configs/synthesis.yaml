# The DT landing controller (airship_dt_control.synthesis.DTLandingController), one
# section per part, loaded by airship_dt_control.synthesis.load_synthesis_config into the
# frozen dataclasses of airship_dt_control.synthesis.config (an unknown or missing key, a
# wrong unit or an out-of-range value is an error naming this file and the key).
# Every number is {value, unit[, note]} and converted to SI on load.
program:            # u_i(tau, A_i) on the scenario's segments (eq. 10), Bernstein polynomials
  side_swivel_degree: 2
  side_lever_degree: 2
  elevator_degree: 1
  rear_lever_degree: 1
  elevator_free: true     # false: the elevator held at 0 (the paper's mu_AUT)
  min_last_segment: {value: 10, unit: s, note: "the last segment [t_(r-1), T] at least this long"}
  final_swivel_min: {value: 60, unit: deg, note: "the side swivel on the last segment at least this far up"}
cost:               # I = G + integral of Phi (eq. 6)
  lever: {value: 0.01, unit: "1", note: "times (side lever^2 + rear lever^2)"}
  elevator: {value: 0.1, unit: "1", note: "times (elevator / its limit)^2"}
  swivel_rate: {value: 0.1, unit: "1", note: "times (d mu/dt / rate limit)^2"}
  lever_rate: {value: 1.0, unit: "1", note: "[s^2] times the squared lever rates"}
  pitch_rate: {value: 100, unit: "1", note: "[s^2/rad^2] times q^2"}
  pitch: {value: 30, unit: "1", note: "[1/rad^2] times theta^2"}
  sink: {value: 0.1, unit: "1", note: "[s^2/m^2] times (dh/dt)^2"}
  acceleration: {value: 100, unit: "1", note: "[s^4/m^2] times (du/dt^2 + dw/dt^2)"}
  clearance: {value: 0.3, unit: "1", note: "times the sum over the gear points of 1 / (1 + exp(h_k / clearance_height))"}
  clearance_height: {value: 1.5, unit: m}
  approach: {value: 1.0, unit: "1", note: "[s^2/m^2] times (dx_E/dt)^2 times the sum over the gear points of 1 / (1 + exp(h_k / approach_height))"}
  approach_height: {value: 5, unit: m}
  schedule: {value: 0.1, unit: "1", note: "[1/s^2] times (T - the scenario's landing time)^2 / 2"}
  terminal_pitch_rate: {value: 1000, unit: "1", note: "[s^2/rad^2] times q(T)^2 / 2"}
  proximal: {value: 1.0e-4, unit: "1", note: "times the squared change of A per channel range"}
touchdown:          # S(A) = 0 at the touchdown time T (eq. 12)
  sink_rate: {value: 0.08, unit: m/s, note: "dh/dt(T) = -sink_rate"}
  distance_scale: {value: 1, unit: m, note: "rows of S in m divided by this"}
  speed_scale: {value: 0.1, unit: m/s, note: "rows of S in m/s divided by this"}
  pitch_scale: {value: 0.01, unit: rad, note: "the pitch row divided by this"}
solver:             # SQP with daqp QP subproblems (eqs. 12-13 with the actuator limits)
  planning_tol: {value: 1.0e-9, unit: "1", note: "tolerance of the planning propagations"}
  constraint_tol: {value: 1.0e-2, unit: "1", note: "||S||_inf of the scaled rows: 1 cm, 1 mm/s, 1e-4 rad"}
  optimality_tol: {value: 1.0e-3, unit: "1", note: "||dL/dA||_inf relative to max(1, ||dI/dA||_inf)"}
  max_iterations: 4
  max_evaluations: 3
  cold_max_iterations: 300
  line_search_trials: 8
  trust_radius: {value: 0.1, unit: "1", note: "largest step of a tracking cycle, per channel range (T: per 10 s)"}
  cold_radius: {value: 0.25, unit: "1", note: "the same in a cold start"}
  regularisation: {value: 1.0e-9, unit: "1"}
  elastic_weight: {value: 1.0e+4, unit: "1"}
supervisor:
  freeze_time: {value: 2.5, unit: s, note: "time to go below which the last program flies as it stands"}
  overrun_grace: {value: 3, unit: s}
  replan_horizon: {value: 15, unit: s, note: "a fresh plan's first guess of the touchdown at least this far ahead"}
  lost_constraint_norm: {value: 1.0, unit: "1", note: "a tracking cycle ending with ||S||_inf above this is lost"}
  replan_after: 5       # lost cycles in a row that start a fresh plan
disturbance:
  wind_time_constant: {value: 10, unit: s, note: "low-pass of the measured wind: the plan's wind"}
