//VTK::System::Dec

// One brick per vertex, drawn without attributes: the brick is gl_VertexID
// (x fastest on the brick grid). Its value range per component (apron
// included) is read from the range texture and decoded to the coordinates
// VTK's ray caster looks its tables up with, as VTK computes them
// (vtkBrickCuller::UploadBricks).
uniform sampler3D brickRanges; // (low, high) per brick; component c in slices c * gz ..
uniform vec3 brickGrid;        // bricks along each axis
uniform int numberOfComponents;
uniform float maximumCode;    // 255 or 65535: normalised codes of the data's values; 0: coordinates
uniform float signedDivisor;  // 127 or 32767: signed data, stored less -127 or -32767; 0: unsigned
uniform vec2 rangeDecode[4];  // VTK's in_volume_scale and in_volume_bias per component
uniform float rangeMargin[4]; // widening: a bound on the float rounding of t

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
      // v as VTK's texture returns it: the unsigned normalised value itself,
      // or the signed one (SNORM: max(x / 127, -1)); then t as VTK computes it.
      vec2 v = range;
      if (signedDivisor > 0.0)
      {
        v = (floor(range * maximumCode + 0.5) - signedDivisor) / signedDivisor;
      }
      range = v * rangeDecode[c].x + rangeDecode[c].y + vec2(-rangeMargin[c], rangeMargin[c]);
    }
    low[c] = range.x;
    high[c] = range.y;
  }
  vertexBrickIndex = float(b);
  vertexBrickLow = low;
  vertexBrickHigh = high;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
