"""Running a game: the clock, the environment seam, the robot's drivers, the session that ticks
the py_trees tree, the stop contract, and supervision."""
