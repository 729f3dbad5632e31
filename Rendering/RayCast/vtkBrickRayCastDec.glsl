
// BrickVertex (vtkBrickRayCastPass): per-pixel window depths of the nearest
// and farthest face of the visible bricks (entry 2 / exit -1: no brick).
uniform sampler2D bv_entryDepth;
uniform sampler2D bv_exitDepth;
// 0: leave VTK's rays as they are (e.g. every brick is visible).
uniform int bv_skipping;
// A ray without a visible brick: 0 discarded, 1 one (transparent) sample at
// its start, for blend modes whose pixels VTK always writes opaque.
uniform int bv_emptyRays;
// 1 when the camera is inside a visible brick: rays then start where VTK
// starts them (the nearest face would be that brick's exit).
uniform int bv_entryFromRayStart;
