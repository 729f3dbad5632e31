
// BrickVertex (vtkBrickRayCastPass): per-pixel window depths of the nearest
// and farthest face of the visible bricks (entry 2 / exit -1: no brick).
uniform sampler2D bv_entryDepth;
uniform sampler2D bv_exitDepth;
// Normalized device coordinates -> point index (the inverse of the matrix the
// entry/exit pass projected the bricks with).
uniform mat4 bv_windowToIndex;
// 0: leave VTK's rays as they are (e.g. every brick is visible).
uniform int bv_skipping;
// A ray without a visible brick: 0 discarded, 1 one (transparent) sample at
// its start, for blend modes whose pixels VTK always writes opaque.
uniform int bv_emptyRays;
// 1 when the camera is inside a visible brick: rays then start where VTK
// starts them (the nearest face would be that brick's exit).
uniform int bv_entryFromRayStart;
// 1 when the ray must end where VTK ends it (only its start moves).
uniform int bv_keepRayEnd;
// The surviving bricks (1) on the brick grid, and where samples fall on it:
// point index = texture coordinate * scale + offset, brick = index / cells.
uniform sampler3D bv_occupancy;
#ifdef BV_TEXTURE_BLOCKS
// A volume in texture blocks: VTK draws one block at a time, its texture
// coordinates span the block's points, whose extent VTK sets per block
// (point data: texel centres on the points).
uniform vec3 bv_extentMin;
#define bv_textureToIndexScale (in_textureExtentsMax - in_textureExtentsMin + vec3(1.0))
#define bv_textureToIndexOffset (in_textureExtentsMin - bv_extentMin - vec3(0.5))
#else
uniform vec3 bv_textureToIndexScale;
uniform vec3 bv_textureToIndexOffset;
#endif
uniform float bv_brickCells;
uniform vec3 bv_brickGrid;
#ifdef BV_LEAP_PROBE
// Per-ray constants of the interior leap (vtkBrickRayCastInit.glsl).
float bv_leapInverseCells;  // 1 / bv_brickCells
vec3 bv_leapSide;           // 1 along the axes the ray goes up, else 0
vec3 bv_leapInverseStep;    // 1 / (one ray step in point-index space)
#if BV_LEAP_PROBE == 0
int bv_leapHops;            // isosurfaces: 0 where this ray's step spans more than a cell
#define BV_LEAP_HOPS bv_leapHops
#else
#define BV_LEAP_HOPS 1024   // most hops per sample
#endif
#endif
#ifdef BV_FAINT
// Skipping within a tolerance (vtkBrickRayCastPass::SetFaintSkipping): per
// brick the largest extinction -log(1 - a) of one of its samples, (R) times
// the opacity correction's factor, (G) as it is; 0 for a culled brick. A leap
// over n samples of largest extinction x drops at most d = min(1, n x) of
// opacity; it costs T P d of the ray's budget bv_faintBudget (an opacity),
// T the ray's transmittance (1 - its alpha so far), P the product of (1 - d)
// over its earlier leaps (README, "Skipping within a tolerance").
uniform sampler3D bv_faintCosts;
uniform float bv_faintBudget;
uniform float bv_faintInverseUnitDistance;
float bv_faintLeft;   // this ray's budget left
float bv_faintKept;   // P: what the ray's leaps so far left of what follows
float bv_faintFactor; // sample distance / unit distance
#endif
