# Parameters of the simulator node (airship_sim.ros.simulator_node).
#   python -m airship_sim.ros.simulator_node --ros-args --params-file msg_configs/simulator.yaml \
#       -p mode:=realtime
# The simulator is the clock source: it runs on wall time (no use_sim_time).
simulator:
  ros__parameters:
    scenario: ""                  # scenario YAML; empty: msg_configs/scenarios/default_landing.yaml
    mode: lockstep                # lockstep (wait for each tick's command) | realtime (wall timer)
    integrator: dt                # dt (Taylor) | rk4 | dop853
    tol: 1.0e-12                  # DT integrator tolerance, 1e-16 .. 1e-3
    command_timeout_s: 2.0        # [s] lockstep: hold the last command after this wall time
                                  #   (tick 0 waits without limit; 0: always wait for ever)
    republish_s: 1.0              # [s] lockstep: re-publish the waiting tick's state this often
    rate_factor: 1.0              # realtime: sim seconds per wall second, 0.01 .. 100
    exit_on_touchdown: true       # exit 0 after touchdown (or the scenario's max_time)
    wait_for: ["/airship/odom:1"] # before tick 0: each /topic:N needs N subscribers
    ready_timeout_s: 30.0         # [s] start anyway after this long
    start_delay_s: 0.3            # [s] extra delay after ready (discovery settles)
    world_frame: map              # frame of poses and wind (REP-105)
    body_frame: base_link         # child frame of the odometry (FLU)
