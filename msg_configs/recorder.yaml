# Parameters of the recorder node (airship_sim.ros.recorder_node).
#   python -m airship_sim.ros.recorder_node --ros-args --params-file msg_configs/recorder.yaml \
#       -p run_name:=my_run
# Writes <output_dir>/<run_name>/ (metadata.yaml + <run_name>_0.mcap), rosbag2 version 9.
recorder:
  ros__parameters:
    output_dir: bags              # folder of the bag folders
    run_name: ""                  # bag folder name; empty: run_<UTC date>_<time>
    # topics: [/clock, /airship/odom]   # record only these (omit: every topic discovered)
    exclude_topics: [/rosout, /parameter_events]   # never recorded when recording all
    discovery_period_s: 0.1       # [s] topic discovery timer, 0.01 .. 10
    queue_depth: 1000             # subscription history depth (keep last), 1 .. 100000
    max_backlog: 1000000          # writer queue bound; beyond it messages count as dropped
    compression: zstd             # MCAP chunk compression: zstd | none
    chunk_size_kib: 1024          # MCAP chunk size, 1 .. 1048576: what a crash loses at most
                                  # (bag_recover finishes the rest)
    drain_quiet_s: 0.3            # [s] at shutdown, stop draining after this long quiet
    drain_timeout_s: 3.0          # [s] at shutdown, drain at most this long
