/**
 * @class   vtkBrickFrameTimer
 * @brief   What the phases of a frame cost: GL timer queries read a frame or
 *          more later, and glFinish-bracketed clocks on calibrating frames.
 *
 * vtkBrickVertexVolumeMapper brackets three phases of its frame with
 * BeginPhase()/EndPhase(): the cull (only on frames that cull), the
 * entry/exit pass and the ray cast (the superclass's render). Every phase
 * gets a GL_TIME_ELAPSED query from a small ring of query objects
 * (RingSize frames); the results are never waited for: each BeginFrame()
 * collects the frames whose queries have completed (GL_QUERY_RESULT_AVAILABLE)
 * and drops a frame whose slot is needed again before its results came in.
 *
 * Timer queries measure what the driver measures: Mesa's llvmpipe times
 * only the work of its rasteriser threads, so vertex, geometry and
 * transform-feedback work reads (nearly) 0 there. A frame begun with
 * `calibrate` therefore also brackets each phase with glFinish() and a CPU
 * clock; the mapper asks for that only on the few frames that calibrate
 * (never on every frame), and compares both to know which phases the
 * queries can be trusted for (GetPhaseTrusted()).
 *
 * Queries are skipped (the phase reads -1) where the context has no timer
 * queries (GL 3.3 / ARB_timer_query) or where some other GL_TIME_ELAPSED
 * query is active (they do not nest). The query objects live in the
 * context of the window of the last BeginFrame() and are released in it.
 *
 * @sa vtkBrickVertexVolumeMapper vtkBrickCostRegression
 */
#ifndef vtkBrickFrameTimer_h
#define vtkBrickFrameTimer_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkWeakPointer.h"                // For the context

#include <deque> // For the completed frames

class vtkOpenGLRenderWindow;
class vtkWindow;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickFrameTimer : public vtkObject
{
public:
  static vtkBrickFrameTimer* New();
  vtkTypeMacro(vtkBrickFrameTimer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Phases
  {
    CULL = 0,
    ENTRY_EXIT = 1,
    RAY_CAST = 2,
    NUMBER_OF_PHASES = 3
  };

  /**
   * Frames whose queries may be in flight at once.
   */
  static constexpr int RingSize = 4;

  /**
   * One frame's measurements, in milliseconds; -1 where a phase did not run
   * or was not measured that way.
   */
  struct Frame
  {
    long long Id = -1;
    bool Calibrated = false;
    bool OneOff = false; // CalibrateRest() was called in it: not compared with the queries
    double GPU[NUMBER_OF_PHASES] = { -1, -1, -1 };
    double CPU[NUMBER_OF_PHASES] = { -1, -1, -1 };
  };

  /**
   * Start a frame in `window`'s context (current). Collects the frames whose
   * results have come in. With `calibrate`, every phase is also bracketed by
   * glFinish() and a CPU clock. Returns the frame's id.
   */
  long long BeginFrame(vtkOpenGLRenderWindow* window, bool calibrate);

  ///@{
  /**
   * Bracket one phase (at most once per frame, not nested).
   */
  void BeginPhase(int phase);
  void EndPhase(int phase);
  ///@}

  /**
   * Calibrate the rest of the frame in progress: the phases not begun yet
   * are bracketed by glFinish() and a CPU clock, and the frame counts as
   * calibrated. For a frame found worth a clock only once it has begun (the
   * first frame in a new configuration). Such a frame, calibrated from its
   * start or not, does not count towards GetPhaseTrusted(): its clock holds
   * one-off work the queries are not meant to see. Returns false outside a frame or within a phase
   * (nothing changes then).
   */
  bool CalibrateRest();

  /**
   * End the frame; a calibrated frame's CPU times are known now.
   */
  void EndFrame();

  /**
   * Take the frames completed so far (oldest first).
   */
  bool PopCompletedFrame(Frame& frame);

  /**
   * Whether the context of the last frame has timer queries.
   */
  vtkGetMacro(QueriesSupported, bool);

  /**
   * Whether the queries of a phase agree with the calibrating clock (at
   * least half of it, or within 0.3 ms, on the median of the calibrated
   * frames seen); false until a calibrated frame ran that phase.
   */
  bool GetPhaseTrusted(int phase) const;

  /**
   * Calibrated frames in which the phase ran (and had a query result).
   */
  int GetNumberOfCalibrations(int phase) const;

  ///@{
  /**
   * The last completed frame's measurements of a phase (ms, -1 if none), for
   * diagnostics and tests.
   */
  double GetLastGPUTime(int phase) const;
  double GetLastCPUTime(int phase) const;
  vtkGetMacro(NumberOfCompletedFrames, int);
  vtkGetMacro(NumberOfDroppedFrames, int);
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkBrickFrameTimer();
  ~vtkBrickFrameTimer() override;

  struct Slot
  {
    long long Frame = -1;
    bool Pending = false;
    bool Issued[NUMBER_OF_PHASES] = { false, false, false };
    unsigned int Queries[NUMBER_OF_PHASES] = { 0, 0, 0 };
  };

  void Collect(bool all);
  void Record(const Frame& frame);

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkWindow* ContextWindow = nullptr;
  bool QueriesSupported = false;
  Slot Slots[RingSize];
  long long NextFrame = 0;
  int Current = -1; // slot of the frame in progress
  bool Calibrating = false;
  bool InFrame = false;
  int ActivePhase = -1;
  double PhaseStart = 0.0;
  std::deque<Frame> Pending;   // CPU times of frames whose queries are in flight
  std::deque<Frame> Completed; // ready for PopCompletedFrame()
  Frame Last;
  int NumberOfCompletedFrames = 0;
  int NumberOfDroppedFrames = 0;
  // Per phase: ratios query / clock of the calibrated frames (a few).
  std::deque<double> Agreement[NUMBER_OF_PHASES];

private:
  vtkBrickFrameTimer(const vtkBrickFrameTimer&) = delete;
  void operator=(const vtkBrickFrameTimer&) = delete;
};

#endif
