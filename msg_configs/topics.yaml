# The project's topics, their standard message types and QoS (REP-103 frames, SI units).
# qos: reliability (reliable | best_effort), durability (volatile | transient_local),
# history keep_last with the given depth. Subscribers use the same profile (rclpy's time source
# subscribes to /clock best-effort depth 1, which is compatible with a reliable publisher).
topics:
  /clock:
    type: rosgraph_msgs/msg/Clock
    publisher: simulator (player when replaying)
    description: simulation time
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /airship/odom:
    type: nav_msgs/msg/Odometry
    publisher: simulator
    description: >-
      state; pose in the world frame "map" (ENU: x along track, y left, z up = altitude),
      twist in the body frame "base_link" (FLU)
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /airship/actuators:
    type: sensor_msgs/msg/JointState
    publisher: simulator
    description: actuator states; named entries, angles in position [rad], thrust in effort [N]
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /airship/actuator_cmd:
    type: sensor_msgs/msg/JointState
    publisher: controller
    description: actuator commands; same names and units as /airship/actuators
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /airship/wind:
    type: geometry_msgs/msg/Vector3Stamped
    publisher: simulator
    description: total wind truth [m/s], world frame
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /airship/gust:
    type: geometry_msgs/msg/Vector3Stamped
    publisher: simulator
    description: gust part of the wind [m/s], world frame
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /airship/events:
    type: std_msgs/msg/String
    publisher: simulator
    description: 'JSON text of events, e.g. {"event": "ballast_drop", "t": 12.5} or touchdown'
    qos: {reliability: reliable, durability: transient_local, depth: 100}
  /airship/sim_diagnostics:
    type: diagnostic_msgs/msg/DiagnosticArray
    publisher: simulator
    description: per tick, integrator steps, clamped / ignored / timed-out commands, limits hit
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /controller/diagnostics:
    type: diagnostic_msgs/msg/DiagnosticArray
    publisher: controller
    description: solve time, iterations, residual, time to go, mode
    qos: {reliability: reliable, durability: volatile, depth: 10}
  /controller/path:
    type: nav_msgs/msg/Path
    publisher: controller
    description: predicted path to touchdown, world frame "map"
    qos: {reliability: reliable, durability: transient_local, depth: 1}
