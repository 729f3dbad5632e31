
// Can a value anywhere in [range.x, range.y] (opacity-table coordinates)
// have a non-zero opacity? The texels a lookup in the range can read are
// floor(x*W - 0.5) .. ceil(y*W - 0.5) (linear) or floor(x*W) .. floor(y*W)
// (nearest), widened by texelTolerance and clamped to the table like
// ClampToEdge; prefixCounts holds the number of non-zero texels in [0, i].
uniform sampler2D prefixCounts;
uniform int tableWidth;
uniform int linearLookup;
uniform float texelTolerance;

float nonZeroTexelsUpTo(float texel)
{
  return texel < 0.0 ? 0.0 : texelFetch(prefixCounts, ivec2(int(texel), 0), 0).r;
}

bool rangeVisible(vec2 range)
{
  float width = float(tableWidth);
  float first, last;
  if (linearLookup == 1)
  {
    first = floor(range.x * width - 0.5 - texelTolerance);
    last = ceil(range.y * width - 0.5 + texelTolerance);
  }
  else
  {
    first = floor(range.x * width - texelTolerance);
    last = floor(range.y * width + texelTolerance);
  }
  first = clamp(first, 0.0, width - 1.0);
  last = clamp(last, 0.0, width - 1.0);
  return nonZeroTexelsUpTo(last) - nonZeroTexelsUpTo(first - 1.0) > 0.0;
}
