"""Tangy on a real robot over ROS: a transport (rosbridge through roslibpy), the robot profile
that maps Tangy's modalities, percepts and joints onto the robot's topics and actions, and the
``ros`` environment. roslibpy is imported only when a connection is made (``pip install
'.[ros]'`` from the clone)."""
