
// BrickVertex sample counting (vtkBrickVertexVolumeMapper::SetSampleCounting):
// samples taken, of those the ones with a non-zero classified opacity, and of
// those taken the ones inside a surviving brick; and samples taken per pixel.
layout(binding = 0, offset = 0) uniform atomic_uint bv_samplesTaken;
layout(binding = 0, offset = 4) uniform atomic_uint bv_samplesNonEmpty;
layout(binding = 0, offset = 8) uniform atomic_uint bv_samplesInVisibleBrick;
layout(r32ui) uniform uimage2D bv_samplesPerPixel;

bool bvInsideVisibleBrick(vec3 position)
{
  vec3 index = position * bv_textureToIndexScale + bv_textureToIndexOffset;
  vec3 brick = clamp(floor(index / bv_brickCells), vec3(0.0), bv_brickGrid - 1.0);
  return texelFetch(bv_occupancy, ivec3(brick), 0).r > 0.0;
}

#if BV_COUNT_NONEMPTY
// The sample's opacity as the ray caster classifies it (its own functions).
float bvClassifiedOpacity(vec3 position)
{
  vec4 scalar = texture3D(in_volume[0], position);
#if BV_COMPONENTS == 1
  scalar.r = scalar.r * in_volume_scale[0].r + in_volume_bias[0].r;
  return computeOpacity(vec4(scalar.r));
#elif BV_INDEPENDENT
  scalar = scalar * in_volume_scale[0] + in_volume_bias[0];
  float opacity = 0.0;
  for (int c = 0; c < BV_COMPONENTS; ++c)
  {
    opacity = max(opacity, computeOpacity(scalar, c));
  }
  return opacity;
#else
  scalar = scalar * in_volume_scale[0] + in_volume_bias[0];
  return computeOpacity(scalar);
#endif
}
#endif
