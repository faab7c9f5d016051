"""ROS 2 nodes (rclpy) over the airship_sim libraries."""
