//VTK::System::Dec

// Keeps the bricks that can change the image and streams their indices
// (transform feedback, rasterisation off) into the surviving-brick buffer.
layout(points) in;
layout(points, max_vertices = 1) out;

in float vertexBrickIndex[];
in vec4 vertexBrickLow[];
in vec4 vertexBrickHigh[];

//BrickVertex::VisibilityTest

out float visibleBrick;

void main()
{
  if (brickVisible(vertexBrickLow[0], vertexBrickHigh[0]))
  {
    visibleBrick = vertexBrickIndex[0];
    EmitVertex();
    EndPrimitive();
  }
}
