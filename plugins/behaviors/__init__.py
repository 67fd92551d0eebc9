"""Behavior executor plugins: speech, gesture, tablet and navigation drivers."""
