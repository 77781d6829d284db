"""Interchange with the tracking field's own tools (optional extras)."""
