"""BrickVertex's benchmark tool (`./run bench`, issue 5).

Modules, one job each:

- `scenes`   what is rendered: data sets, opacity functions, cameras, windows
- `methods`  which mappers, and how each is configured
- `stage`    one window, renderer and volume per scene; timed renders, read-back
- `timing`   interleaved A B A B timing over a camera orbit, and its statistics
- `metrics`  image error (the project's rules), PSNR, SSIM, E and B
- `memory`   the extra CPU and GPU bytes of this mapper
- `runner`   runs one scene (speed rows) or one speed-accuracy sweep
- `plan`     the full and the quick run: which scenes, methods and frame counts
- `results`  results.json / rows.csv: writing, reading and the schema check
- `report`   BENCHMARKS.md from a results file
- `plots`    the PNG plots of the report (matplotlib)
- `paper`    Chae and Shin's published numbers
- `machine`  CPU, Mesa, VTK and git facts of the run
- `progress` the terminal progress bar
"""
