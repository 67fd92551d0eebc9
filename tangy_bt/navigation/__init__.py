"""Navigation: the activity room as a file, its occupancy grid in the ROS map_server format,
and planning on it (paper Sect. 4.4, 5.4.1)."""
