"""Trained models shipped with cocarry (JSON arrays, no pickle)."""
