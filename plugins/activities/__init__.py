"""Activity plugins: one package per activity."""
