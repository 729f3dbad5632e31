//VTK::System::Dec

// A surviving brick, as the cull wrote it (for the occupancy and the
// entry/exit programs): its index, x fastest on the brick grid (exact in a
// float below 2^24 bricks), made a position on the grid.
in float visibleBrick;

uniform vec3 brickGrid; // bricks along each axis

out vec3 vertexBrickIndex;

void main()
{
  int b = int(visibleBrick);
  ivec3 g = ivec3(brickGrid);
  vertexBrickIndex = vec3(b % g.x, (b / g.x) % g.y, b / (g.x * g.y));
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
