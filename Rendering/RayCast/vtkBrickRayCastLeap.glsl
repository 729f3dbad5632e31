
    // BrickVertex interior leaping (vtkBrickRayCastPass). Every sample in a
    // brick the cull dropped is transparent; take none of them past the
    // probed one and go on from the first sample beyond that brick, on VTK's
    // own lattice. The probe is the next sample (BV_LEAP_PROBE 1: it is not
    // taken either), or this one, already taken (0, isosurfaces). For
    // isosurfaces VTK moves its contour index by at most one per sample, so
    // a leap is exact only once the index has caught up with the brick's
    // values: the mapper leaps with at most two contour values (the index then
    // lags by at most one after a taken sample) and rays whose step spans at
    // most one cell (bv_leapHops; then the step into the culled brick crosses
    // no contour, its cell lying in the brick's apron), so the brick's first
    // sample, taken, catches the index up; the brick's other samples, and
    // those of culled bricks next to it, which share points with it, lie in
    // the same interval. VTK's checks after the advance (box, opacity, end)
    // are monotonic along the ray: checked once at the landing sample, they
    // end the ray where VTK's would.
    {
      // One hop per culled brick in a row; every hop after the first probes
      // the next sample. (Kept short: llvmpipe runs every line of it for
      // every sample, whether a lane leaps or not.)
      float bvProbeSteps = float(BV_LEAP_PROBE);
      for (int bvHop = 0; bvHop < BV_LEAP_HOPS && g_currentT < g_terminatePointMax; ++bvHop)
      {
        vec3 bvIndex = (g_dataPos + bvProbeSteps * g_dirStep) * bv_textureToIndexScale +
          bv_textureToIndexOffset;
        // Clamped: a probe past the grid's edge samples the edge bricks'
        // points (clamp to edge), or lies past the end of the ray.
        vec3 bvBrick =
          clamp(floor(bvIndex * bv_leapInverseCells), vec3(0.0), bv_brickGrid - vec3(1.0));
#ifdef BV_FAINT
        // Within the tolerance: a culled brick costs nothing, a faint one
        // what its samples may drop, weighted by what still reaches the eye
        // from there (T P, T rounded up); a brick the budget left cannot pay
        // for is sampled (NaN compares false: sampled too).
        vec2 bvFaint = texelFetch(bv_faintCosts, ivec3(bvBrick), 0).rg;
        float bvExtinction = max(bvFaint.r * bv_faintFactor, bvFaint.g);
        float bvReach = min(1.0, 1.0 - g_fragColor.a + 1.0e-4) * bv_faintKept;
        if (!(bvReach * min(bvExtinction, 1.0) <= bv_faintLeft))
        {
          break;
        }
#else
        if (texelFetch(bv_occupancy, ivec3(bvBrick), 0).r != 0.0)
        {
          break; // a surviving brick: sample it
        }
#endif
        // Whole steps from the probe that stay inside the brick's cells (in
        // point-index space; the apron of the brick ranges covers rounding),
        // to the last sample inside: the loop's own step, or the next hop,
        // then lands on the first one past the brick.
        vec3 bvToFace = ((bvBrick + bv_leapSide) * bv_brickCells - bvIndex) * bv_leapInverseStep;
        float bvLeap =
          floor(max(min(min(bvToFace.x, bvToFace.y), bvToFace.z), 0.0)) + bvProbeSteps;
#ifdef BV_FAINT
        // The leap skips bvLeap samples of this brick (the probe and those
        // after it inside the brick): pay for all of them, or sample it.
        float bvDrop = min(bvExtinction * bvLeap, 1.0);
        if (!(bvReach * bvDrop <= bv_faintLeft))
        {
          break;
        }
        bv_faintLeft -= bvReach * bvDrop;
        bv_faintKept *= 1.0 - bvDrop;
#endif
#if BV_CONTROL == 3
        g_dataPos += bvLeap * g_dirStep; // control: multiplied (rounds differently)
#else
        // Accumulated additions, as the loop takes its steps.
        for (float bvStep = 0.0; bvStep < bvLeap; bvStep += 1.0)
        {
          g_dataPos += g_dirStep;
        }
#endif
        g_currentT += bvLeap;
        bvProbeSteps = 1.0;
      }
    }
