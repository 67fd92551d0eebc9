"""Tangy's arms: from a demonstrator's skeleton to a safe, smooth joint trajectory (Sect. 3.1.3).

skeleton clip (bvh / json) → filter → retarget (geometric IK) → self-collision repair
(pybullet) → time-parameterisation within the joint limits (ruckig) → trajectory.
"""
