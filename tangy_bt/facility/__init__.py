"""A facility: its folder and what both front ends do with it.

The command line and the app are thin callers of :class:`Facility`; neither builds a path in
the folder nor opens the demonstrations store itself (``tests/tangy_bt/test_facility_layer.py``
checks). Where each file lives is :mod:`tangy_bt.facility_folder`, at the bottom of the core.
"""

from tangy_bt.facility.facility import Facility
from tangy_bt.facility.policies import PolicyShelf, TrainedPolicy
from tangy_bt.facility_folder import FACILITY_ENV, FACILITY_HELP, FacilityFolder, default_facility

__all__ = ["FACILITY_ENV", "FACILITY_HELP", "Facility", "FacilityFolder", "PolicyShelf", "TrainedPolicy",
           "default_facility"]
