"""tangy_bt: a behavior-tree runtime in which a socially assistive robot facilitates a group
activity from a policy learned from caregivers' demonstrations.

The paper this implements is Louie & Nejat, "A Social Robot Learning to Facilitate an Assistive
Group-Based Activity from Non-expert Caregivers". Module docstrings name the section they follow.
"""

__version__ = "0.1.0"

#: What an activity plugin may import from the core (``docs/activity-guide.md``). The rest of
#: the core may change between releases without breaking activities; tests check that the
#: shipped activities keep to this list.
PLUGIN_API = (
    "tangy_bt.activity",  # Activity, Game, Option, Player, NotApplicable
    "tangy_bt.behavior",  # BehaviorSpec, Gesture, Command, waiting
    "tangy_bt.world",  # Schema, Feature, WorldState, RobotState, PlayerState
    "tangy_bt.events",  # EventLog, Event
    "tangy_bt.help_requests",  # HelpRequests, help_behaviors, HELP_FEATURE: help requests in any activity
    "tangy_bt.errors",  # TangyError: a one-line message for the user
    "tangy_bt.camera",  # CameraView: what a camera driver shows the caregivers
    "tangy_bt.hookspecs",  # hookimpl
    "tangy_bt.registry",  # PluginRegistry, for commands a plugin adds
    "tangy_bt.cli.numbers",  # seed, positive_int, finite_float: argument types for those commands
    "tangy_bt.roster",  # read_roster: the residents file
    "tangy_bt.facility",  # default_facility: where a facility's files live
    "tangy_bt.atomic_files",  # write_text_atomic, atomic_writer: files appear whole or not at all
    "tangy_bt.csv_cells",  # writer, unguard: CSV cells no spreadsheet runs as a formula
    "tangy_bt.reading",  # read_json, read_text: bounded, strict reading of a plugin's own files
    "tangy_bt.runtime.clock",  # Clock
    "tangy_bt.learning.demonstrations",  # Demonstrations, read_file: starter demonstrations
    "tangy_bt.sim.players",  # SimulatedGroup
    "tangy_bt.sim.simulated_room",  # SimulatedRoom, for type hints of simulated players
    "tangy_bt.testing",  # pytest fixtures for a plugin's tests: tangy_game, tangy_teaching, tangy_store
)
