# Parameters of the controller node (airship_dt_control.ros.controller_node).
#   python -m airship_dt_control.ros.controller_node --ros-args \
#       --params-file msg_configs/controller.yaml -p controller:=baseline
# Keep the node's section before the /** one: rcl stores -p overrides under /**, and the entry
# that comes later in the file wins, so -p then overrides this file as expected.
controller:
  ros__parameters:
    controller: dt                # dt | baseline | package.module:factory
    scenario: ""                  # scenario YAML; empty: the default landing
    stale_timeout_s: 1.0          # [s] sim time without a state: stale (last command held)
    stale_wall_s: 5.0             # [s] wall time without a state: stale
    path_every: 10                # publish the predicted path every n-th cycle (0: never)
    warm_up: true                 # one throwaway cycle before subscribing (compiles kernels)
/**:
  ros__parameters:
    use_sim_time: true            # every node but the simulator runs on /clock
