//VTK::System::Dec

// One brick vertex: the brick's index on the brick grid and the range of its
// values (apron included) per component, in table-lookup coordinates.
in vec3 brickIndex;
in vec4 brickLow;
in vec4 brickHigh;

out vec3 vertexBrickIndex;
out vec4 vertexBrickLow;
out vec4 vertexBrickHigh;

void main()
{
  vertexBrickIndex = brickIndex;
  vertexBrickLow = brickLow;
  vertexBrickHigh = brickHigh;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
