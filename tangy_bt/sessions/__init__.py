"""Every game and teaching session, kept in the facility folder (``FACILITY/sessions/``).

:mod:`record` writes one session as JSON Lines while it runs (the record of truth),
:mod:`archive` lists, reads and deletes kept sessions, :mod:`retention` says how long they are
kept, :mod:`recording` is where the CLI and the app start a record, and :mod:`mcap_export`
turns a record into an MCAP file that Foxglove and Lichtblick open.
"""

#: Where ``tangy run --foxglove`` serves (:mod:`.foxglove_live`); here so the CLI's parser can
#: name them without importing the server.
LIVE_HOST, LIVE_PORT = "127.0.0.1", 8765
