#include "FrameRecorder.h"

namespace bvviewer
{

//------------------------------------------------------------------------------
bool FrameRecorder::Open(const std::string& path, std::string& error)
{
  this->CSV.open(path, std::ios::out | std::ios::trunc);
  if (!this->CSV)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  this->CSV << "frame,label,ms,fps,skipping,active,visible,total,brick_size,culls,cull_ms,view\n";
  return true;
}

//------------------------------------------------------------------------------
void FrameRecorder::Add(FrameStats stats)
{
  stats.Frame = ++this->Frames;
  const int mode = stats.Skipping ? 1 : 0;
  // An exponential average over about the last 8 frames, after the first few.
  const double weight = this->Count[mode] < 8 ? 1.0 / (this->Count[mode] + 1) : 0.125;
  this->AverageMilliseconds[mode] += weight * (stats.Milliseconds - this->AverageMilliseconds[mode]);
  ++this->Count[mode];
  this->Last = stats;
  if (this->CSV.is_open())
  {
    const double fps = stats.Milliseconds > 0.0 ? 1000.0 / stats.Milliseconds : 0.0;
    this->CSV << stats.Frame << "," << stats.Label << "," << stats.Milliseconds << "," << fps << ","
              << stats.Skipping << "," << stats.SkippingActive << "," << stats.VisibleBricks << ","
              << stats.TotalBricks << "," << stats.BrickSize << "," << stats.CullCount << ","
              << stats.CullMilliseconds << "," << stats.View << "\n";
    this->CSV.flush();
  }
}

//------------------------------------------------------------------------------
double FrameRecorder::GetFramesPerSecond(bool skipping) const
{
  const int mode = skipping ? 1 : 0;
  return this->Count[mode] && this->AverageMilliseconds[mode] > 0.0
    ? 1000.0 / this->AverageMilliseconds[mode]
    : 0.0;
}

} // namespace bvviewer
