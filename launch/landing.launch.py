"""ros2 launch airship_dt_control landing.launch.py [scenario:=...] [controller:=dt|baseline]
[command_timeout_s:=S]

The default landing on a real Jazzy install: simulator, controller and recorder nodes with the
package's msg_configs params files (lock-step; the simulator exits at touchdown and the launch
shuts down). Not executed in the wheel-only environment; launch and launch_ros are imported
inside generate_launch_description only.
"""

from __future__ import annotations

from typing import Any


def generate_launch_description() -> Any:
    import os

    from ament_index_python.packages import get_package_share_directory
    from launch.actions import DeclareLaunchArgument, EmitEvent, RegisterEventHandler
    from launch.event_handlers import OnProcessExit
    from launch.events import Shutdown
    from launch.substitutions import LaunchConfiguration
    from launch_ros.actions import Node

    from launch import LaunchDescription

    share = get_package_share_directory("airship_dt_control")
    cfg = os.path.join(share, "msg_configs")
    scenario = LaunchConfiguration("scenario")
    controller = LaunchConfiguration("controller")
    run_name = LaunchConfiguration("run_name")
    command_timeout = LaunchConfiguration("command_timeout_s")
    simulator = Node(
        package="airship_dt_control", executable="airship_simulator", name="simulator",
        output="screen",
        parameters=[os.path.join(cfg, "simulator.yaml"),
                    {"scenario": scenario, "command_timeout_s": command_timeout,
                     "wait_for": ["/airship/odom:2", "/airship/actuator_cmd:2"]}])
    return LaunchDescription([
        DeclareLaunchArgument("scenario", default_value="",
                              description="scenario YAML (empty: the default landing)"),
        DeclareLaunchArgument("controller", default_value="dt", description="dt | baseline"),
        DeclareLaunchArgument("run_name", default_value="", description="bag folder name"),
        DeclareLaunchArgument("command_timeout_s", default_value="2.0",
                              description="lock-step: hold the last command after this wall "
                                          "time [s] (tick 0 waits; 0: wait for ever)"),
        Node(package="airship_dt_control", executable="recorder", name="recorder",
             output="screen",
             parameters=[os.path.join(cfg, "recorder.yaml"), {"run_name": run_name}]),
        Node(package="airship_dt_control", executable="airship_controller", name="controller",
             output="screen",
             parameters=[os.path.join(cfg, "controller.yaml"),
                         {"controller": controller, "scenario": scenario,
                          "use_sim_time": True}]),
        simulator,
        RegisterEventHandler(OnProcessExit(target_action=simulator,
                                           on_exit=[EmitEvent(event=Shutdown())])),
    ])
