//VTK::System::Dec

// One brick per vertex, drawn without attributes: the brick is gl_VertexID
// (x fastest on the brick grid). Its value range per component (apron
// included) is read from the range texture and decoded to the coordinates
// VTK's ray caster looks its tables up with (vtkBrickCuller::UploadBricks).
uniform sampler3D brickRanges; // (low, high) per brick; component c in slices c * gz ..
uniform vec3 brickGrid;        // bricks along each axis
uniform int numberOfComponents;
uniform float maximumCode;   // 255 or 65535: normalised codes of the data's values; 0: coordinates
uniform vec2 rangeDecode[4]; // table coordinate = x + code * y

out float vertexBrickIndex;
out vec4 vertexBrickLow;
out vec4 vertexBrickHigh;

void main()
{
  int b = gl_VertexID;
  ivec3 g = ivec3(brickGrid);
  ivec3 p = ivec3(b % g.x, (b / g.x) % g.y, b / (g.x * g.y));
  vec4 low = vec4(0.0);
  vec4 high = vec4(0.0);
  for (int c = 0; c < numberOfComponents; ++c)
  {
    vec2 range = texelFetch(brickRanges, p + ivec3(0, 0, c * g.z), 0).rg;
    if (maximumCode > 0.0)
    {
      range = rangeDecode[c].x + floor(range * maximumCode + 0.5) * rangeDecode[c].y;
    }
    low[c] = range.x;
    high[c] = range.y;
  }
  vertexBrickIndex = float(b);
  vertexBrickLow = low;
  vertexBrickHigh = high;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
