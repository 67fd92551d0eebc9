"""Built-in plugins (installed as ``tangy_plugins``), registered through the ``tangy_bt``
entry-point group exactly as a third-party package's would be."""
