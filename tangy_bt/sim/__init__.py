"""The simulated activity room that stands in for hardware: seats, help buttons, the robot's base."""
