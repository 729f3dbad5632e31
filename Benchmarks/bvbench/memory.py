"""Extra memory of this mapper, against the volume texture VTK uploads anyway.

CPU: the cached brick ranges (vtkDataArray::GetActualMemorySize, KiB).
GPU: measured by the mapper itself (vtkBrickVertexVolumeMapper::
GetGPUMemorySize, every GL buffer and texture it allocated beyond VTK's
mapper, counted where it is allocated and released; TestBrickGPUMemory checks
it against what GL reports), and the part that grows with the number of
bricks (GetBrickGPUMemorySize: brick ranges, survivor indices, occupancy);
the rest grows with the ray grid (entry/exit targets) or with neither (the
opacity prefix table). Sample-counting buffers count only in counting mode.

The volume texture: voxels x components x bytes per value as VTK 9.2 uploads
it (8-bit types 1 byte, 16-bit types 2, everything else 4).
"""
OPACITY_TABLE_WIDTH = 1024
BYTES_PER_VALUE = {"unsigned char": 1, "char": 1, "signed char": 1, "short": 2,
                   "unsigned short": 2}


def volume_texture_bytes(facts):
    return facts["voxels"] * facts["components"] * BYTES_PER_VALUE.get(facts["dtype"], 4)


def brick_memory(mapper, facts, ray_grid=None):
    """CPU and GPU bytes of `mapper` after a skipping frame (ray_grid is
    unused: the mapper's counters include the entry/exit targets)."""
    bricks = mapper.GetNumberOfBricks()
    ranges = mapper.GetBrickRanges()
    cpu = ranges.GetActualMemorySize() * 1024 if ranges is not None else 0
    grid = [0, 0, 0]
    mapper.GetBrickGrid(grid)
    total = mapper.GetGPUMemorySize()
    brick_part = mapper.GetBrickGPUMemorySize()
    volume = volume_texture_bytes(facts)
    return {"bricks": bricks, "brick_grid": list(grid), "cpu_bytes": int(cpu),
            "gpu_bytes": int(total), "brick_gpu_bytes": int(brick_part),
            "gpu_detail": {"bricks": int(brick_part), "other": int(total - brick_part)},
            "volume_texture_bytes": int(volume),
            "gpu_fraction": total / volume if volume else None,
            "brick_gpu_fraction": brick_part / volume if volume else None,
            "cpu_fraction": cpu / volume if volume else None}
