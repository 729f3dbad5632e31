//VTK::System::Dec

// Keeps the bricks that can change the image and streams them (transform
// feedback, rasterisation off) into the surviving-brick buffer.
layout(points) in;
layout(points, max_vertices = 1) out;

in vec3 vertexBrickIndex[];
in vec4 vertexBrickLow[];
in vec4 vertexBrickHigh[];

//BrickVertex::VisibilityTest

out vec4 visibleBrick;

void main()
{
  if (brickVisible(vertexBrickLow[0], vertexBrickHigh[0]))
  {
    visibleBrick = vec4(vertexBrickIndex[0], 1.0);
    EmitVertex();
    EndPrimitive();
  }
}
