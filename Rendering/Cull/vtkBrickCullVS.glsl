//VTK::System::Dec

// One brick vertex: the brick's index on the brick grid and the range of its
// values (apron included) in opacity-table coordinates.
in vec3 brickIndex;
in vec2 brickRange;

out vec3 vertexBrickIndex;
out vec2 vertexBrickRange;

void main()
{
  vertexBrickIndex = brickIndex;
  vertexBrickRange = brickRange;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
