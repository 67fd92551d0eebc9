"""Files ``tangy new`` copies into a new plugin package (``*.tmpl``, with ``{{name}}``-style
fields filled in). They are data, not code of this package."""
