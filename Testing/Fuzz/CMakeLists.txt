# The differential scene generator's fixed-seed subset (./run fuzz runs the
# long campaigns): 20 cases of seed 1, no shrinking, its own example database.
brickvertex_add_test(Fuzz-Subset
  LABELS python fuzz
  TIMEOUT 400
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz.py" --seed 1 --cases 20 --no-shrink)
