//VTK::System::Dec

// A surviving brick, as the cull wrote it: its index on the brick grid.
in vec4 visibleBrick;

out vec3 vertexBrickIndex;

void main()
{
  vertexBrickIndex = visibleBrick.xyz;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
