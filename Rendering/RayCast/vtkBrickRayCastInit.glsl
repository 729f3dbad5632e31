
  // BrickVertex empty-space skipping (vtkBrickRayCastPass). VTK has set the
  // ray up (jitter, clipping planes, depth of opaque geometry); this only
  // moves the start to the first visible brick and the end past the last one,
  // keeping every sample on VTK's own lattice. Off (bv_skipping == 0) when
  // there is nothing to skip, without changing the shader text.
  if (bv_skipping == 1)
  {
    vec2 bvWindowCoord = (gl_FragCoord.xy - in_windowLowerLeftCorner) * in_inverseWindowSize;
    float bvExitDepth = texture2D(bv_exitDepth, bvWindowCoord).r;
#if BV_CONTROL == 1
    float bvSavedMax = g_terminatePointMax;
#else
    if (bvExitDepth < 0.0)
    {
      // No visible brick on this ray: every sample would be transparent.
      discard;
    }
#endif

    // Window depth to texture coordinates, the way VTK unprojects the depth
    // of opaque geometry (its termination set-up). Note: no VTK shader tag may
    // appear in this file, not even in a comment: VTK would substitute it.
    mat4 bvWindowToTexture = ip_inverseTextureDataAdjusted * in_inverseVolumeMatrix[0] *
      in_inverseModelViewMatrix * in_inverseProjectionMatrix;
    float bvStepLength2 = dot(g_dirStep, g_dirStep);

    // End one step past the exit (the loop samples up to ceil(g_terminatePointMax)).
    vec4 bvExit = bvWindowToTexture * WindowToNDC(gl_FragCoord.x, gl_FragCoord.y, bvExitDepth);
    float bvExitSteps = dot(bvExit.xyz / bvExit.w - g_dataPos, g_dirStep) / bvStepLength2;
    g_terminatePointMax = min(g_terminatePointMax, max(ceil(bvExitSteps) + 1.0, 0.0));

    // Start one whole step before the entry.
    float bvSkip = 0.0;
    if (bv_entryFromRayStart == 0)
    {
      float bvEntryDepth = texture2D(bv_entryDepth, bvWindowCoord).r;
      vec4 bvEntry = bvWindowToTexture * WindowToNDC(gl_FragCoord.x, gl_FragCoord.y, bvEntryDepth);
      float bvEntrySteps = dot(bvEntry.xyz / bvEntry.w - g_dataPos, g_dirStep) / bvStepLength2;
      bvSkip = max(floor(bvEntrySteps) - 1.0, 0.0);
    }
#if BV_CONTROL == 1
    // Control: the same lookups, nothing applied.
    g_terminatePointMax = bvExitDepth < -2.0 ? 0.0 : bvSavedMax;
  }
#else
    if (bvSkip > max(ceil(g_terminatePointMax), 0.0))
    {
      // The ray ends (opaque geometry) before it reaches a visible brick.
      discard;
    }

#if BV_CONTROL == 3
    // Control: the start computed as origin + k * step (rounds differently).
    g_dataPos += bvSkip * g_dirStep;
#else
    // Take the skipped steps exactly as the loop takes them (accumulated
    // additions, not g_dataPos + k * g_dirStep, which rounds differently), so
    // that every sample lands where VTK's would.
    for (float bvStep = 0.0; bvStep < bvSkip; bvStep += 1.0)
    {
      g_dataPos += g_dirStep;
    }
#endif
#if BV_CONTROL == 2
    // Control: half a step off the lattice (must change the image).
    g_dataPos += 0.5 * g_dirStep;
#endif
    g_currentT = bvSkip;
  }
#endif
