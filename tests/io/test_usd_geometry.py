"""The ocean mesh's compiled points and normals against their numpy definition, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.frame import SurfaceFields
from shipwake_cli.grid import Grid
from shipwake_cli.io import usd_geometry as geo


def surface(grid: Grid, seed: int) -> SurfaceFields:
    """Random fields, with a patch displaced onto one point (normals of no length) and a NaN."""
    rng = np.random.default_rng(seed)
    f = {k: rng.standard_normal(grid.shape).astype(np.float32) for k in ("height", "dx", "dy")}
    x, y = grid.mesh_m()
    f["dx"][:4, :5] = (-x[:4, :5]).astype(np.float32)
    f["dy"][:4, :5] = (-y[:4, :5]).astype(np.float32)
    f["height"][:4, :5] = 0.0
    f["height"][-1, -1] = np.nan
    zero = np.zeros(grid.shape, np.float32)
    return SurfaceFields(height=f["height"], wake=zero, dx=f["dx"], dy=f["dy"], foam=zero)


@pytest.mark.parametrize("up_axis", ["Y", "Z"])
@pytest.mark.parametrize("shape", [(2, 2), (3, 7), (40, 33)])
def test_compiled_mesh_arrays_are_the_numpy_bits(up_axis: str, shape: tuple[int, int]):
    grid = Grid.from_domain((3.0, -1.0), (shape[1] * 1.5, shape[0] * 1.5), 1.5)
    s = surface(grid, shape[0])
    got = geo.ocean_stage_arrays(grid, s, up_axis)
    want = geo.ocean_stage_arrays_numpy(grid, s, up_axis)
    for a, b in zip(got, want, strict=True):
        np.testing.assert_array_equal(a.view(np.uint32), b.view(np.uint32))
    if shape[0] >= 4:
        flat = got[1].reshape(*shape, 3)[1, 1]
        np.testing.assert_array_equal(flat, [0, 1, 0] if up_axis == "Y" else [0, 0, 1])
