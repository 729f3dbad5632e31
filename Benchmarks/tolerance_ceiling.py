"""The ceiling of any guaranteed skipping tolerance (issue 14) on a scene: how
many samples a rule that keeps every pixel within e may drop at most, found
by an oracle that sees every sample of every ray.

  ./run python Benchmarks/tolerance_ceiling.py [--scenes engine-tail ...]
      [--rays 96] [--views 3] [--levels 1 2 4 8] [--json out.json]

Per ray (a grid of rays x rays pixels over the front's 384^2 view, each
orbit position), marched through the volume at the scene's sample distance
with trilinear values and VTK's opacity correction 1 - (1 - a)^(d / unit):
- N: the ray's non-transparent samples up to VTK's early termination
  (accumulated opacity 1 - 1/255): the fewest samples an exact skipper,
  however fine, must take;
- K(e): the most of them an oracle may drop while the opacity they carry,
  each weighted by the transmittance in front of it (sum of T_i * alpha_i,
  the bound the mapper's budget enforces), stays within e, faintest first.

Dropping a sample of opacity alpha behind transmittance T in front of
material of colour C changes the pixel by about T * alpha * C: where the
faint tail lies in front of bright material (as here) the bound is what the
pixel really moves, so no rule with a per-pixel guarantee may drop more. The
ceiling on the sample count is sum(N) / sum(N - K(e)); the measured rule
(Benchmarks/tolerance.py) also drops the transparent samples of the faint
bricks it skips, which an exact skipper at a coarser brick size takes too.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402
import vtk  # noqa: E402,F401
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

from bvbench import front, scenes, stage as stages  # noqa: E402

DATA = os.environ.get("BRICKVERTEX_DATA_DIR",
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data"))
THRESHOLD = 1.0 - 1.0 / 255.0  # VTK's early ray termination


def rays_of_view(st, n):
    """World-space origins and unit directions of n x n rays over the window."""
    ren = st.renderer
    w, h = st.window.GetSize()
    origins, dirs = [], []
    for j in range(n):
        for i in range(n):
            x, y = (i + 0.5) * w / n, (j + 0.5) * h / n
            ren.SetDisplayPoint(x, y, 0.0)
            ren.DisplayToWorld()
            near = np.array(ren.GetWorldPoint()[:3]) / ren.GetWorldPoint()[3]
            ren.SetDisplayPoint(x, y, 1.0)
            ren.DisplayToWorld()
            far = np.array(ren.GetWorldPoint()[:3]) / ren.GetWorldPoint()[3]
            d = far - near
            origins.append(near)
            dirs.append(d / np.linalg.norm(d))
    return np.array(origins), np.array(dirs)


def trilinear(values, p):
    """values[z, y, x] at continuous index points p (m, 3) as (x, y, z)."""
    dims = np.array(values.shape[::-1])
    p = np.clip(p, 0.0, dims - 1.000001)
    i0 = np.floor(p).astype(np.int64)
    f = p - i0
    x0, y0, z0 = i0[:, 0], i0[:, 1], i0[:, 2]
    fx, fy, fz = f[:, 0], f[:, 1], f[:, 2]
    out = np.zeros(len(p))
    for dz in (0, 1):
        for dy in (0, 1):
            for dx in (0, 1):
                wgt = (fx if dx else 1 - fx) * (fy if dy else 1 - fy) * (fz if dz else 1 - fz)
                out += wgt * values[z0 + dz, y0 + dy, x0 + dx]
    return out


def march(image, values, opacity, origins, dirs, step, unit):
    """Per ray, the corrected opacities of its samples inside the box (list of arrays)."""
    lo = np.array(image.GetOrigin())
    spacing = np.array(image.GetSpacing())
    hi = lo + spacing * (np.array(image.GetDimensions()) - 1)
    xs, ys = zip(*opacity)
    out = []
    for o, d in zip(origins, dirs):
        with np.errstate(divide="ignore", invalid="ignore"):
            t1 = (lo - o) / d
            t2 = (hi - o) / d
        tmin = np.nanmax(np.minimum(t1, t2))
        tmax = np.nanmin(np.maximum(t1, t2))
        if not (tmax > tmin and tmax > 0):
            continue
        t = np.arange(max(tmin, 0.0), tmax, step)
        pts = (o + t[:, None] * d - lo) / spacing
        a = np.interp(trilinear(values, pts), xs, ys)
        out.append(1.0 - np.power(1.0 - np.clip(a, 0.0, 1.0), step / unit))
    return out


def ray_counts(alpha, budgets):
    """(N, [K(e) for e in budgets]) of one ray."""
    t = np.concatenate([[1.0], np.cumprod(1.0 - alpha)[:-1]])
    ended = np.nonzero(1.0 - t > THRESHOLD)[0]
    if len(ended):
        alpha, t = alpha[:ended[0]], t[:ended[0]]
    keep = alpha > 0.0
    w = np.sort((t * alpha)[keep])
    csum = np.cumsum(w)
    return int(keep.sum()), [int(np.searchsorted(csum, e, side="right")) for e in budgets]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    front.tail_scene_arguments(p)
    p.add_argument("--rays", type=int, default=96)
    p.add_argument("--levels", type=int, nargs="*", default=[1, 2, 4, 8])
    p.add_argument("--json")
    args = p.parse_args()
    out = []
    budgets = [level / 255.0 for level in args.levels]
    by_name = {s.name: s for s in front.front_scenes()}
    cache = scenes.DataCache(DATA)
    print("%-18s %8s %10s  %s" % ("scene", "rays", "N per ray",
                                  "  ".join("ceiling %d/255" % level for level in args.levels)))
    for name in args.scenes:
        scene = by_name[name].copy(views=args.views, sample_distance=args.sample_distance)
        if not cache.available(scene):
            print("%s: data absent, skipped" % name)
            continue
        image = cache.load(scene)
        dims = image.GetDimensions()
        values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float64).reshape(
            dims[2], dims[1], dims[0])
        st = stages.Stage(image, scene)
        unit = st.property.GetScalarOpacityUnitDistance()
        total_n, total_k, hit = 0, [0] * len(budgets), 0
        for view in range(scene.views):
            st.set_view(view)
            origins, dirs = rays_of_view(st, args.rays)
            for alpha in march(image, values, scene.opacity, origins, dirs, st.sample_distance, unit):
                n, ks = ray_counts(alpha, budgets)
                if n == 0:
                    continue
                hit += 1
                total_n += n
                total_k = [a + b for a, b in zip(total_k, ks)]
        st.close()
        ceilings = {str(level): total_n / max(total_n - k, 1) for level, k in zip(args.levels, total_k)}
        print("%-18s %8d %10.1f  %s" % (name, hit, total_n / max(hit, 1), "  ".join(
            "%13.3fx" % ceilings[str(level)] for level in args.levels)))
        sys.stdout.flush()
        out.append({"scene": name, "rays": hit, "samples_per_ray": total_n / max(hit, 1),
                    "rays_per_side": args.rays, "views": scene.views,
                    "sample_distance": args.sample_distance, "ceiling": ceilings})
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
