"""tangy_bt: a behavior-tree runtime in which a socially assistive robot facilitates a group
activity from a policy learned from caregivers' demonstrations.

The paper this implements is Louie & Nejat, "A Social Robot Learning to Facilitate an Assistive
Group-Based Activity from Non-expert Caregivers". Module docstrings name the section they follow.
"""

__version__ = "0.1.0"
