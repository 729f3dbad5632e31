//VTK::System::Dec

// Marks a surviving brick's texel in the occupancy texture (one texel per
// brick, one layer per brick slice): a point on texel (x, y) of layer z.
layout(points) in;
layout(points, max_vertices = 1) out;

in vec3 vertexBrickIndex[];

uniform vec3 brickGrid; // bricks along each axis

void main()
{
  vec3 b = vertexBrickIndex[0];
  gl_Layer = int(b.z);
  gl_Position = vec4(2.0 * (b.xy + 0.5) / brickGrid.xy - 1.0, 0.0, 1.0);
  EmitVertex();
  EndPrimitive();
}
