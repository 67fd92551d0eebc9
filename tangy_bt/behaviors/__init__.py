"""A facility's own behaviors: the customised and created ones, kept as files in its folder,
the five steps that make them, and how the runtime binds the created ones."""
