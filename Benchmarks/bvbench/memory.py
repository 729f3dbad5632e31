"""Extra memory of this mapper, against the volume texture VTK uploads anyway.

CPU: the cached brick ranges (vtkDataArray::GetActualMemorySize, KiB).
GPU: computed from the counts, as the mapper allocates them
(Rendering/Cull/vtkBrickCuller.cxx, Rendering/EntryExit/):

- brick vertices: 11 floats per brick (index xyz, low and high RGBA);
- survivor buffer (transform-feedback output): 4 floats per brick, sized for
  every brick;
- two RGBA32F brick-range textures and one R8 occupancy texture on the brick
  grid;
- the opacity prefix table: W floats per component test, W taken as VTK's
  opacity table width (1024 here; the exact width is not exposed);
- two R32F entry/exit targets on the ray grid (the window divided by the
  image sample distance).

Not counted: the sample-counting buffers (only in counting mode), VTK's own
textures (the same as the baseline's), shader programs.

The volume texture: voxels x components x bytes per value as VTK 9.2 uploads
it (8-bit types 1 byte, 16-bit types 2, everything else 4).
"""
OPACITY_TABLE_WIDTH = 1024
BYTES_PER_VALUE = {"unsigned char": 1, "char": 1, "signed char": 1, "short": 2,
                   "unsigned short": 2}


def volume_texture_bytes(facts):
    return facts["voxels"] * facts["components"] * BYTES_PER_VALUE.get(facts["dtype"], 4)


def brick_memory(mapper, facts, ray_grid):
    """CPU and GPU bytes of `mapper` after a skipping frame; ray_grid is
    (width, height) of the ray-cast image."""
    bricks = mapper.GetNumberOfBricks()
    ranges = mapper.GetBrickRanges()
    cpu = ranges.GetActualMemorySize() * 1024 if ranges is not None else 0
    grid = [0, 0, 0]
    mapper.GetBrickGrid(grid)
    w, h = ray_grid
    gpu = {
        "brick_vertices": bricks * 11 * 4,
        "survivor_buffer": bricks * 4 * 4,
        "range_textures": 2 * bricks * 4 * 4,
        "occupancy_texture": bricks,
        "prefix_table": OPACITY_TABLE_WIDTH * facts["components"] * 4,
        "entry_exit_targets": 2 * w * h * 4,
    }
    volume = volume_texture_bytes(facts)
    total = sum(gpu.values())
    return {"bricks": bricks, "brick_grid": list(grid), "cpu_bytes": int(cpu),
            "gpu_bytes": int(total), "gpu_detail": gpu, "volume_texture_bytes": int(volume),
            "gpu_fraction": total / volume if volume else None,
            "cpu_fraction": cpu / volume if volume else None}
