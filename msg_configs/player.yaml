# Parameters of the player node (airship_sim.ros.player_node).
#   python -m airship_sim.ros.player_node --ros-args --params-file msg_configs/player.yaml \
#       -p bag:=bags/my_run -p rate:=2.0
player:
  ros__parameters:
    bag: ""                       # bag folder to play (required; set with -p bag:=...)
    rate: 1.0                     # playback speed factor, 0.001 .. 1000
    loop: false                   # restart at the end (the clock jumps back to the start)
    # topics: [/airship/odom]     # replay only these (omit: all recorded topics)
    publish_clock: true           # /clock from bag time (a recorded /clock is not replayed)
    clock_frequency_hz: 0.0       # /clock rate in bag time; 0: one tick before each message
    start_offset_s: 0.0           # [s] skip this much bag time at the start
    start_delay_s: 1.0            # [s] wait after start before publishing (discovery)
    queue_depth: 1000             # publisher history depth
    exit_on_end: true             # exit 0 when playback ends
