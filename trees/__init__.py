"""Tree definitions: the same tree teaches and facilitates, only the deciding node differs."""
