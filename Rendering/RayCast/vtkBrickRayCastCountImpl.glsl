
    // BrickVertex sample counting: this iteration's sample, if it was taken.
    if (!g_skip)
    {
      atomicCounterIncrement(bv_samplesTaken);
      imageAtomicAdd(bv_samplesPerPixel, ivec2(gl_FragCoord.xy), 1u);
#if BV_COUNT_NONEMPTY
      if (bvClassifiedOpacity(g_dataPos) > 0.0)
      {
        atomicCounterIncrement(bv_samplesNonEmpty);
      }
#endif
      if (bvInsideVisibleBrick(g_dataPos))
      {
        atomicCounterIncrement(bv_samplesInVisibleBrick);
      }
    }
