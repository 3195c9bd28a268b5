"""The splat pyramid's layout, shared by its numpy side and its compiled kernels."""

MARGIN_NODES = 2
"""Pyramid nodes beyond the grid on each side (the B-spline reaches 2 nodes)."""

MAX_LEVELS = 12

TILE = 32
"""Nodes per side of the pyramid's tiles: only tiles near samples are computed."""
