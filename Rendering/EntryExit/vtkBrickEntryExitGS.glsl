//VTK::System::Dec

// Expands a visible brick into the faces of its cube that lie on the boundary
// of the visible region (a face shared with a visible neighbour can be
// neither the nearest entry nor the farthest exit of any ray; the cull's
// occupancy texture says which neighbours survived), projected like
// VTK's own proxy box. The cube spans the brick's cells in point-index space,
// grown by a margin: every pixel VTK's box covers near the brick is covered
// here too whatever the rounding of the two projections, and the entry moves
// earlier and the exit later, which only ever costs a few samples.
layout(points) in;
layout(triangle_strip, max_vertices = 24) out;

in vec3 vertexBrickIndex[];

uniform mat4 indexToClip; // point index -> clip coordinates
uniform vec3 brickCells;  // cells per brick along each axis
uniform vec3 lastPoint;   // largest point index along each axis
uniform float margin;     // growth of the cube on every side, in voxels
uniform vec3 brickGrid;   // bricks along each axis
uniform sampler3D brickOccupancy; // per brick: 1 survived the cull, 0 culled

vec4 corners[8];

bool neighbourVisible(ivec3 brick)
{
  if (any(lessThan(brick, ivec3(0))) || any(greaterThanEqual(vec3(brick), brickGrid)))
  {
    return false;
  }
  return texelFetch(brickOccupancy, brick, 0).r > 0.5;
}

void face(ivec3 neighbour, int a, int b, int c, int d)
{
  if (neighbourVisible(neighbour))
  {
    return;
  }
  gl_Position = corners[a];
  EmitVertex();
  gl_Position = corners[b];
  EmitVertex();
  gl_Position = corners[c];
  EmitVertex();
  gl_Position = corners[d];
  EmitVertex();
  EndPrimitive();
}

void main()
{
  vec3 low = vertexBrickIndex[0] * brickCells;
  vec3 high = min(low + brickCells, lastPoint) + margin;
  low -= margin;
  for (int i = 0; i < 8; ++i)
  {
    vec3 p = vec3((i & 1) != 0 ? high.x : low.x, (i & 2) != 0 ? high.y : low.y,
      (i & 4) != 0 ? high.z : low.z);
    corners[i] = indexToClip * vec4(p, 1.0);
  }
  ivec3 brick = ivec3(vertexBrickIndex[0]);
  face(brick - ivec3(1, 0, 0), 0, 2, 4, 6); // -x
  face(brick + ivec3(1, 0, 0), 1, 3, 5, 7); // +x
  face(brick - ivec3(0, 1, 0), 0, 1, 4, 5); // -y
  face(brick + ivec3(0, 1, 0), 2, 3, 6, 7); // +y
  face(brick - ivec3(0, 0, 1), 0, 1, 2, 3); // -z
  face(brick + ivec3(0, 0, 1), 4, 5, 6, 7); // +z
}
