
// Can a brick change the image? (vtkBrickClassifier; its CPU twin.) low and
// high hold the brick's value range per component in the coordinates VTK's
// ray caster looks its tables up with. Rules: 0 some value in [low, high] has
// a non-zero opacity; 1 some value <= high does (maximum intensity); 2 some
// value >= low does (minimum intensity); 3 [low, high] meets an interval.
// A table lookup in [x, y] can read the texels floor(x*W - 0.5) ..
// ceil(y*W - 0.5) (linear) or floor(x*W) .. floor(y*W) (nearest), widened by
// a tolerance and clamped to the table like ClampToEdge; prefixCounts row t
// holds the number of non-zero texels in [0, i] of test t's table.
uniform sampler2D prefixCounts;
uniform int visibilityRule;
uniform int numberOfTests;
uniform int testComponent[8];
uniform int tableWidth[8];
uniform int linearLookup[8];
uniform float texelTolerance[8];
uniform vec2 testInterval[8];

float nonZeroTexelsUpTo(int test, float texel)
{
  return texel < 0.0 ? 0.0 : texelFetch(prefixCounts, ivec2(int(texel), test), 0).r;
}

bool tableTouches(int test, float low, float high)
{
  float width = float(tableWidth[test]);
  float tolerance = texelTolerance[test];
  float first, last;
  if (linearLookup[test] == 1)
  {
    first = floor(low * width - 0.5 - tolerance);
    last = ceil(high * width - 0.5 + tolerance);
  }
  else
  {
    first = floor(low * width - tolerance);
    last = floor(high * width + tolerance);
  }
  first = clamp(first, 0.0, width - 1.0);
  last = clamp(last, 0.0, width - 1.0);
  return nonZeroTexelsUpTo(test, last) - nonZeroTexelsUpTo(test, first - 1.0) > 0.0;
}

bool brickVisible(vec4 low, vec4 high)
{
  for (int test = 0; test < numberOfTests; ++test)
  {
    int c = testComponent[test];
    float lo = low[c];
    float hi = high[c];
    if (visibilityRule == 3)
    {
      if (hi >= testInterval[test].x && lo <= testInterval[test].y)
      {
        return true;
      }
      continue;
    }
    if (visibilityRule == 1)
    {
      lo = -1e30;
    }
    else if (visibilityRule == 2)
    {
      hi = 1e30;
    }
    if (tableTouches(test, lo, hi))
    {
      return true;
    }
  }
  return false;
}
