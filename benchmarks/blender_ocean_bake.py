"""Bake Blender's Ocean modifier (run inside Blender; used by bench_vs_blender.py).

    blender -b --factory-startup --python benchmarks/blender_ocean_bake.py -- \\
        OUTDIR RESOLUTION FRAMES SPATIAL_SIZE WIND_MPS

Sets up a plane with an Ocean modifier (Phillips spectrum, choppiness 1,
normals and foam on; ``resolution`` r bakes r^2 x r^2 pixels in Blender 3.4),
bakes frames 1..FRAMES into OUTDIR (disp_####.exr, normal_####.exr,
foam_####.exr: RGBA half float, ZIP) and prints one line
``BAKE_SECONDS <s>``: the time from starting the bake to the last file in place.
The bake runs as a Blender job in a thread; this script waits for its files.
"""

from __future__ import annotations

import os
import sys
import time

import bpy


def _files_done(outdir: str, frames: int) -> bool:
    names = [f"{kind}_{f:04d}.exr" for f in range(1, frames + 1) for kind in ("disp", "normal")]
    names.append(f"foam_{frames:04d}.exr")
    return all(os.path.exists(os.path.join(outdir, n)) for n in names)


def main() -> None:
    args = sys.argv[sys.argv.index("--") + 1 :]
    outdir, resolution, frames = args[0], int(args[1]), int(args[2])
    size, wind = float(args[3]), float(args[4])
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.mesh.primitive_plane_add(size=2)
    plane = bpy.context.active_object
    ocean = plane.modifiers.new("Ocean", "OCEAN")
    ocean.resolution = resolution
    ocean.viewport_resolution = 1  # the bake alone is measured, not the viewport mesh
    ocean.spatial_size = round(size)
    ocean.wind_velocity = wind
    ocean.spectrum = "PHILLIPS"
    ocean.choppiness = 1.0
    ocean.use_normals = True
    ocean.use_foam = True
    ocean.frame_start = 1
    ocean.frame_end = frames
    ocean.filepath = outdir.rstrip("/") + "/"
    start = time.perf_counter()
    with bpy.context.temp_override(object=plane, active_object=plane, selected_objects=[plane]):
        bpy.ops.object.ocean_bake(modifier="Ocean", free=False)
    while not _files_done(outdir, frames):
        time.sleep(0.02)
    last = os.path.join(outdir, f"foam_{frames:04d}.exr")
    size_before = -1
    while os.path.getsize(last) != size_before:  # the last file finished writing
        size_before = os.path.getsize(last)
        time.sleep(0.05)
    print(f"BAKE_SECONDS {time.perf_counter() - start:.3f}", flush=True)


main()
