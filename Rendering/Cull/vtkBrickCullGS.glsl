//VTK::System::Dec

// Keeps the bricks whose value range can have a non-zero opacity and streams
// them (transform feedback, rasterisation off) into the surviving-brick buffer.
layout(points) in;
layout(points, max_vertices = 1) out;

in vec3 vertexBrickIndex[];
in vec2 vertexBrickRange[];

//BrickVertex::VisibilityTest

out vec4 visibleBrick;

void main()
{
  if (rangeVisible(vertexBrickRange[0]))
  {
    visibleBrick = vec4(vertexBrickIndex[0], 1.0);
    EmitVertex();
    EndPrimitive();
  }
}
