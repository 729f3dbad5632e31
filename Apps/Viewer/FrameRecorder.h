// FrameRecorder: the figures of every rendered frame, the frames/s shown in
// the title bar and on screen (kept apart for skipping on and off, so that
// the baseline's rate stays visible after toggling), and the --record CSV:
//
//   frame,label,ms,fps,skipping,active,visible,total,brick_size,culls,cull_ms,view
//
// `ms` is the wall time of one render, finished on the GPU (glFinish);
// `skipping` whether it was requested, `active` whether the mapper used it;
// `visible`/`total` the bricks of the last cull; `culls` the mapper's cull
// count and `cull_ms` the time of its last cull.
#ifndef bvviewer_FrameRecorder_h
#define bvviewer_FrameRecorder_h

#include <fstream>
#include <string>

namespace bvviewer
{

struct FrameStats
{
  int Frame = 0;
  std::string Label; // what asked for the frame: "render", "screenshot", "interactive", ...
  double Milliseconds = 0.0;
  bool Skipping = false;
  bool SkippingActive = false;
  int VisibleBricks = -1;
  int TotalBricks = 0;
  int BrickSize = 0;
  bool AutomaticBrickSize = false;
  int CullCount = 0;
  double CullMilliseconds = 0.0;
  std::string View; // volume, entry, exit
  std::string FallbackReason;
};

class FrameRecorder
{
public:
  /// Start writing the CSV file (header first).
  bool Open(const std::string& path, std::string& error);

  /// Record a frame (numbered here), writing its CSV row if open.
  void Add(FrameStats stats);

  /// Smoothed frames/s of the frames with skipping on (or off); 0 if none.
  double GetFramesPerSecond(bool skipping) const;

  int GetNumberOfFrames() const { return this->Frames; }
  const FrameStats& GetLast() const { return this->Last; }

private:
  std::ofstream CSV;
  int Frames = 0;
  FrameStats Last;
  double AverageMilliseconds[2] = { 0.0, 0.0 }; // [skipping off, on]
  int Count[2] = { 0, 0 };
};

} // namespace bvviewer

#endif
