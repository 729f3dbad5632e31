# The benchmark tool (Benchmarks/bench.py, `./run bench`): its quick run,
# checked for content (schema, every row's image error within the limits,
# consistent sample counts, the report), never for timings. Two parts: the
# generated scenes (always), and the scenes that read ../shared/data (label
# data: skipped when absent, a failure under BRICKVERTEX_REQUIRE_DATA=1).
brickvertex_add_test(Bench-QuickGenerated LABELS bench TIMEOUT 420
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchQuick.py" generated)
brickvertex_add_test(Bench-QuickRealData LABELS bench data TIMEOUT 420
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchQuick.py" real)
# The tolerance's study tools (Benchmarks/tolerance.py, tolerance_ceiling.py),
# small, on one shared data set.
brickvertex_add_test(Bench-ToleranceTools LABELS bench data TIMEOUT 300
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestToleranceTools.py")
# The census's check (Benchmarks/census_check.py): predicted against counted
# samples, small, on a generated scene.
brickvertex_add_test(Bench-CensusCheck LABELS bench TIMEOUT 300
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCensusCheck.py")
# The regime grid (`./run bench --grid`, Benchmarks/bvbench/grid.py): its
# quick run with two rounds per orbit position, checked for content.
brickvertex_add_test(Bench-GridQuick LABELS bench TIMEOUT 420
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGridQuick.py")
