"""The caregivers' app (``tangy app``): facilitate and teach an activity in a browser.

NiceGUI serves it; :mod:`tangy_bt.app.live` runs the game on the wall clock in a thread of its
own, :mod:`tangy_bt.app.state` holds what every tab shares, :mod:`tangy_bt.app.frame` draws
the frame each page (a module of its own) is drawn in, and :mod:`tangy_bt.app.security`
guards an app that listens beyond this computer.
"""
