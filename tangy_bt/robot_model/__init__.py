"""Tangy\x27s robot description (URDF), shipped as package data."""
