
  // BrickVertex empty-space skipping (vtkBrickRayCastPass). VTK has set the
  // ray up (jitter, clipping planes, depth of opaque geometry); this only
  // moves the start to the first visible brick and the end past the last one,
  // keeping every sample on VTK's own lattice. Off (bv_skipping == 0) when
  // there is nothing to skip, without changing the shader text.
  if (bv_skipping == 1)
  {
    vec2 bvWindowCoord = (gl_FragCoord.xy - in_windowLowerLeftCorner) * in_inverseWindowSize;
    float bvExitDepth = texture2D(bv_exitDepth, bvWindowCoord).r;
    // Steps to skip at the start, and the step after which the ray ends
    // (counted from the start VTK set up).
    float bvSkip = 0.0;
    float bvEnd = g_terminatePointMax;
    bool bvEmpty = bvExitDepth < 0.0; // no visible brick on this ray
    if (!bvEmpty)
    {
      // Window depth to texture coordinates: to point indices with the
      // inverse of the entry/exit pass's projection (composed in double on
      // the CPU; a product of VTK's float matrices rounds by voxels far from
      // the origin), then to VTK's texture coordinates. Note: no VTK shader
      // tag may appear in this file, not even in a comment: VTK would
      // substitute it.
      float bvStepLength2 = dot(g_dirStep, g_dirStep);

      // Where this ray leaves the texture box (VTK ends it there), in steps;
      // the faces it can leave through are those ahead in each direction.
      float bvBoxExit = 1e30;
      for (int bvAxis = 0; bvAxis < 3; ++bvAxis)
      {
        if (g_dirStep[bvAxis] > 0.0)
        {
          bvBoxExit = min(bvBoxExit, (in_texMax[0][bvAxis] - g_dataPos[bvAxis]) / g_dirStep[bvAxis]);
        }
        else if (g_dirStep[bvAxis] < 0.0)
        {
          bvBoxExit = min(bvBoxExit, (in_texMin[0][bvAxis] - g_dataPos[bvAxis]) / g_dirStep[bvAxis]);
        }
      }

      // End one step past the exit (the loop samples up to ceil(g_terminatePointMax)).
      vec4 bvExit = bv_windowToIndex * WindowToNDC(gl_FragCoord.x, gl_FragCoord.y, bvExitDepth);
      vec3 bvExitTexture =
        (bvExit.xyz / bvExit.w - bv_textureToIndexOffset) / bv_textureToIndexScale;
      float bvExitSteps = dot(bvExitTexture - g_dataPos, g_dirStep) / bvStepLength2;
      if (bv_keepRayEnd == 0)
      {
        bvEnd = min(bvEnd, max(ceil(bvExitSteps) + 1.0, 0.0));
      }

      // Start one whole step before the entry, never past this box's exit
      // (a partitioned volume's other blocks hold the bricks further on).
      if (bv_entryFromRayStart == 0)
      {
        float bvEntryDepth = texture2D(bv_entryDepth, bvWindowCoord).r;
        vec4 bvEntry = bv_windowToIndex * WindowToNDC(gl_FragCoord.x, gl_FragCoord.y, bvEntryDepth);
        vec3 bvEntryTexture =
          (bvEntry.xyz / bvEntry.w - bv_textureToIndexOffset) / bv_textureToIndexScale;
        float bvEntrySteps = dot(bvEntryTexture - g_dataPos, g_dirStep) / bvStepLength2;
        bvEmpty = bvEntrySteps > bvBoxExit + 1.0;
        bvSkip = clamp(floor(bvEntrySteps) - 1.0, 0.0, max(floor(bvBoxExit) - 1.0, 0.0));
      }
      // The ray ends (opaque geometry) before it reaches a visible brick.
      bvEmpty = bvEmpty || bvSkip > max(ceil(bvEnd), 0.0);
    }
#if BV_CONTROL != 1
    if (bvEmpty)
    {
      if (bv_emptyRays == 0)
      {
        discard; // every sample would be transparent
      }
      // One sample at the start, transparent here, so that blend modes that
      // always write an opaque pixel write the same one.
      bvSkip = 0.0;
      bvEnd = 0.0;
    }

    // Count steps from the new start (exact: the values are whole numbers
    // below 2^24, or VTK's float end minus one), so that VTK's loop and its
    // isosurface start-up (at step 0) see what they expect.
    g_terminatePointMax = bvEnd - bvSkip;
    g_currentT = 0.0;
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
#endif
  }
#ifdef BV_FAINT
  bv_faintLeft = bv_faintBudget;
  bv_faintKept = 1.0;
  bv_faintFactor = in_sampleDistance * bv_faintInverseUnitDistance;
#endif
#ifdef BV_LEAP_PROBE
  {
    // The interior leap's per-ray constants; an axis the ray does not move
    // along never limits a leap.
    vec3 bvStepIndex = g_dirStep * bv_textureToIndexScale;
    bv_leapInverseCells = 1.0 / bv_brickCells;
    bv_leapSide = vec3(greaterThanEqual(bvStepIndex, vec3(0.0)));
    bv_leapInverseStep = vec3(1e30);
    for (int bvAxis = 0; bvAxis < 3; ++bvAxis)
    {
      if (bvStepIndex[bvAxis] != 0.0)
      {
        bv_leapInverseStep[bvAxis] = 1.0 / bvStepIndex[bvAxis];
      }
    }
#if BV_LEAP_PROBE == 0
    // Isosurfaces: a step of at most one cell along every axis cannot cross
    // a contour on entering a culled brick (the cell it comes from lies in
    // the brick's apron); a longer one might, so that ray does not leap.
    bv_leapHops = any(greaterThan(abs(bvStepIndex), vec3(1.0))) ? 0 : 1024;
#endif
  }
#endif
