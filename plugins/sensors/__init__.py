"""Sensor driver plugins: each fills one percept the activities read."""
