"""Errors a person can act on.

Anything raised as :class:`TangyError` is shown by the command line as a single line naming
what is wrong, with exit status 2, never as a traceback: the people who launch a game are
recreation staff, not programmers.
"""


class TangyError(Exception):
    """A problem with the user's input or setup, worded for the person who has to fix it."""


class SchemaError(TangyError):
    """A world state that does not fit the activity's declared schema."""


class PolicyError(TangyError):
    """A policy that cannot be used: unreadable, for another activity, or inconsistent."""


class PluginError(TangyError):
    """A plugin or driver that is missing or does not fit its hook."""


class PluginFault(Exception):
    """A plugin broke its contract during a game (a world state outside its own schema, say).

    Not the user's mistake: the command line names the plugin and exits with status 3.
    """

    def __init__(self, activity: str, message: str) -> None:
        super().__init__(message)
        self.activity = activity
