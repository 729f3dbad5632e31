//VTK::System::Dec
//VTK::Output::Dec

// Never runs: the cull draws with rasterisation discarded.
void main()
{
  gl_FragData[0] = vec4(0.0);
}
