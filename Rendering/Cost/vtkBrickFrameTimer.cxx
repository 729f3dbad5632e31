#include "vtkBrickFrameTimer.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>

vtkStandardNewMacro(vtkBrickFrameTimer);

namespace
{
double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

// Calibrated frames kept per phase to judge its queries.
constexpr size_t AgreementWindow = 5;
}

//------------------------------------------------------------------------------
vtkBrickFrameTimer::vtkBrickFrameTimer() = default;

//------------------------------------------------------------------------------
vtkBrickFrameTimer::~vtkBrickFrameTimer()
{
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->ContextWindow);
  }
}

//------------------------------------------------------------------------------
long long vtkBrickFrameTimer::BeginFrame(vtkOpenGLRenderWindow* window, bool calibrate)
{
  if (this->InFrame)
  {
    this->EndFrame(); // a frame left open (an early return): close it
  }
  if (this->Context && this->Context != window)
  {
    this->ReleaseGraphicsResources(this->ContextWindow);
    window->MakeCurrent();
  }
  if (!this->Context)
  {
    this->Context = window;
    this->ContextWindow = window;
    // Timer queries are core in OpenGL 3.3.
    this->QueriesSupported = (GLEW_VERSION_3_3 || GLEW_ARB_timer_query) != 0;
    if (this->QueriesSupported)
    {
      vtkOpenGLClearErrorMacro();
      for (Slot& slot : this->Slots)
      {
        glGenQueries(NUMBER_OF_PHASES, slot.Queries);
      }
      vtkOpenGLCheckErrorMacro("failed to create timer queries");
    }
  }
  this->Collect(false);
  const long long id = this->NextFrame++;
  this->Current = static_cast<int>(id % RingSize);
  Slot& slot = this->Slots[this->Current];
  if (slot.Pending)
  {
    // Its results did not come in within RingSize frames: never wait.
    slot.Pending = false;
    ++this->NumberOfDroppedFrames;
    this->Pending.erase(std::remove_if(this->Pending.begin(), this->Pending.end(),
                          [&](const Frame& f) { return f.Id == slot.Frame; }),
      this->Pending.end());
  }
  slot.Frame = id;
  std::fill(slot.Issued, slot.Issued + NUMBER_OF_PHASES, false);
  this->Calibrating = calibrate;
  this->InFrame = true;
  this->ActivePhase = -1;
  Frame frame;
  frame.Id = id;
  frame.Calibrated = calibrate;
  this->Pending.push_back(frame);
  return id;
}

//------------------------------------------------------------------------------
void vtkBrickFrameTimer::BeginPhase(int phase)
{
  if (!this->InFrame || phase < 0 || phase >= NUMBER_OF_PHASES || this->ActivePhase >= 0)
  {
    return;
  }
  this->ActivePhase = phase;
  if (this->Calibrating)
  {
    glFinish(); // what came before is not this phase's
    this->PhaseStart = NowMs();
  }
  Slot& slot = this->Slots[this->Current];
  if (this->QueriesSupported && !slot.Issued[phase])
  {
    GLint active = 0;
    glGetQueryiv(GL_TIME_ELAPSED, GL_CURRENT_QUERY, &active);
    if (active == 0) // time-elapsed queries do not nest: leave another's alone
    {
      glBeginQuery(GL_TIME_ELAPSED, slot.Queries[phase]);
      slot.Issued[phase] = true;
    }
  }
}

//------------------------------------------------------------------------------
void vtkBrickFrameTimer::EndPhase(int phase)
{
  if (!this->InFrame || phase != this->ActivePhase)
  {
    return;
  }
  this->ActivePhase = -1;
  Slot& slot = this->Slots[this->Current];
  if (slot.Issued[phase])
  {
    glEndQuery(GL_TIME_ELAPSED);
    slot.Pending = true;
  }
  if (this->Calibrating)
  {
    glFinish();
    const double ms = NowMs() - this->PhaseStart;
    for (Frame& f : this->Pending)
    {
      if (f.Id == slot.Frame)
      {
        f.CPU[phase] = ms;
      }
    }
  }
}

//------------------------------------------------------------------------------
bool vtkBrickFrameTimer::CalibrateRest()
{
  if (!this->InFrame || this->ActivePhase >= 0)
  {
    return false;
  }
  for (Frame& f : this->Pending)
  {
    if (f.Id == this->Slots[this->Current].Frame)
    {
      f.Calibrated = f.OneOff = true;
    }
  }
  this->Calibrating = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickFrameTimer::EndFrame()
{
  if (!this->InFrame)
  {
    return;
  }
  if (this->ActivePhase >= 0)
  {
    this->EndPhase(this->ActivePhase);
  }
  this->InFrame = false;
  if (!this->Slots[this->Current].Pending)
  {
    // No query ran: the frame is complete now (CPU times only, if any).
    this->Collect(false);
  }
}

//------------------------------------------------------------------------------
void vtkBrickFrameTimer::Collect(bool all)
{
  while (!this->Pending.empty())
  {
    Frame frame = this->Pending.front();
    if (this->InFrame && frame.Id == this->Slots[this->Current].Frame)
    {
      return; // the frame in progress
    }
    Slot& slot = this->Slots[frame.Id % RingSize];
    if (slot.Frame == frame.Id && slot.Pending)
    {
      // Queries complete in order: the last one issued tells for all.
      int last = -1;
      for (int p = 0; p < NUMBER_OF_PHASES; ++p)
      {
        last = slot.Issued[p] ? p : last;
      }
      GLint available = 0;
      glGetQueryObjectiv(slot.Queries[last], GL_QUERY_RESULT_AVAILABLE, &available);
      if (!available && !all)
      {
        return;
      }
      for (int p = 0; p < NUMBER_OF_PHASES; ++p)
      {
        if (slot.Issued[p])
        {
          GLuint64 ns = 0;
          glGetQueryObjectui64v(slot.Queries[p], GL_QUERY_RESULT, &ns);
          frame.GPU[p] = static_cast<double>(ns) * 1e-6;
        }
      }
      slot.Pending = false;
    }
    this->Pending.pop_front();
    this->Record(frame);
  }
}

//------------------------------------------------------------------------------
void vtkBrickFrameTimer::Record(const Frame& frame)
{
  if (frame.Calibrated && !frame.OneOff)
  {
    for (int p = 0; p < NUMBER_OF_PHASES; ++p)
    {
      if (frame.CPU[p] >= 0.0 && frame.GPU[p] >= 0.0)
      {
        const bool agrees = frame.GPU[p] >= 0.5 * frame.CPU[p] || frame.CPU[p] - frame.GPU[p] < 0.3;
        this->Agreement[p].push_back(agrees ? 1.0 : 0.0);
        if (this->Agreement[p].size() > AgreementWindow)
        {
          this->Agreement[p].pop_front();
        }
      }
    }
  }
  this->Last = frame;
  ++this->NumberOfCompletedFrames;
  this->Completed.push_back(frame);
  if (this->Completed.size() > 64)
  {
    this->Completed.pop_front(); // nobody collects them
  }
}

//------------------------------------------------------------------------------
bool vtkBrickFrameTimer::PopCompletedFrame(Frame& frame)
{
  if (this->Completed.empty())
  {
    return false;
  }
  frame = this->Completed.front();
  this->Completed.pop_front();
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickFrameTimer::GetPhaseTrusted(int phase) const
{
  if (phase < 0 || phase >= NUMBER_OF_PHASES || this->Agreement[phase].empty())
  {
    return false;
  }
  double agreeing = 0.0;
  for (double a : this->Agreement[phase])
  {
    agreeing += a;
  }
  return 2.0 * agreeing > static_cast<double>(this->Agreement[phase].size());
}

//------------------------------------------------------------------------------
int vtkBrickFrameTimer::GetNumberOfCalibrations(int phase) const
{
  return phase >= 0 && phase < NUMBER_OF_PHASES ? static_cast<int>(this->Agreement[phase].size())
                                                : 0;
}

//------------------------------------------------------------------------------
double vtkBrickFrameTimer::GetLastGPUTime(int phase) const
{
  return phase >= 0 && phase < NUMBER_OF_PHASES ? this->Last.GPU[phase] : -1.0;
}

//------------------------------------------------------------------------------
double vtkBrickFrameTimer::GetLastCPUTime(int phase) const
{
  return phase >= 0 && phase < NUMBER_OF_PHASES ? this->Last.CPU[phase] : -1.0;
}

//------------------------------------------------------------------------------
void vtkBrickFrameTimer::ReleaseGraphicsResources(vtkWindow* window)
{
  if (window && window != this->ContextWindow)
  {
    return; // nothing of ours lives in that window's context
  }
  if (window && this->QueriesSupported)
  {
    static_cast<vtkOpenGLRenderWindow*>(window)->MakeCurrent();
    for (Slot& slot : this->Slots)
    {
      if (slot.Queries[0])
      {
        glDeleteQueries(NUMBER_OF_PHASES, slot.Queries);
      }
    }
  }
  for (Slot& slot : this->Slots)
  {
    slot = Slot();
  }
  // Frames still in flight are lost with their queries.
  this->NumberOfDroppedFrames += static_cast<int>(this->Pending.size());
  this->Pending.clear();
  this->InFrame = false;
  this->ActivePhase = -1;
  this->Context = nullptr;
  this->ContextWindow = nullptr;
  this->QueriesSupported = false;
}

//------------------------------------------------------------------------------
void vtkBrickFrameTimer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QueriesSupported: " << this->QueriesSupported << "\n";
  os << indent << "NumberOfCompletedFrames: " << this->NumberOfCompletedFrames << "\n";
  os << indent << "NumberOfDroppedFrames: " << this->NumberOfDroppedFrames << "\n";
  const char* names[NUMBER_OF_PHASES] = { "cull", "entry/exit", "ray cast" };
  for (int p = 0; p < NUMBER_OF_PHASES; ++p)
  {
    os << indent << "Phase " << names[p] << ": last GPU " << this->Last.GPU[p] << " ms, CPU "
       << this->Last.CPU[p] << " ms, queries " << (this->GetPhaseTrusted(p) ? "trusted" : "not trusted")
       << " (" << this->Agreement[p].size() << " calibrations)\n";
  }
}
