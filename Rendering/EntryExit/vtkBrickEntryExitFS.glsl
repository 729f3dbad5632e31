//VTK::System::Dec
//VTK::Output::Dec

// Every face writes its window depth to both targets; blending keeps the
// minimum in the first (the nearest entry) and the maximum in the second (the
// farthest exit). Faces in front of the near plane are depth-clamped to 0.
void main()
{
  float depth = clamp(gl_FragCoord.z, 0.0, 1.0);
  gl_FragData[0] = vec4(depth);
  gl_FragData[1] = vec4(depth);
}
