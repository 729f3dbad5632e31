/**
 * @class   vtkBrickCostExplorer
 * @brief   Chooses the configuration (brick size, leaping) to render next
 *          from predicted frame costs: exploits the cheapest, explores a
 *          candidate only when its uncertainty says it might win, within a
 *          bounded budget of frames and a bounded slowdown.
 *
 * Every frame the mapper gives each candidate configuration its predicted
 * frame cost (mean and standard deviation of the mean, from
 * vtkBrickCostModel), the cost the switching frame adds (bricks uploaded
 * and culled again, a shader compiled for the first time), and the relative
 * gain a switch to it must promise. Choose() then
 *
 * - stays while an exploration runs (FramesPerExploration frames);
 * - switches (exploits) to the cheapest predicted candidate when it beats
 *   the current one by at least max(Hysteresis, its own margin) and the
 *   saving repays the switch within SwitchHorizon frames; a candidate not
 *   measured since the last Refresh() must do so at its pessimistic bound
 *   (mean + Confidence * sd), else it is left to exploration;
 * - else explores the candidate with the lowest optimistic bound
 *   (mean - Confidence * sd) if that bound beats the current one by the same
 *   margin, the candidate has not been measured twice since the last
 *   Refresh(), the budget allows, and its pessimistic frame (mean +
 *   Confidence * sd + switch cost) is at most MaximumSlowdown times the last
 *   frame;
 * - after an exploration, keeps the explored candidate only if it beats the
 *   one before by the margin (hysteresis), else goes back (that frame counts
 *   as exploring too: GetReturning()).
 *
 * A candidate is explored at most once between two Refresh() calls (and not
 * at all once measured twice): the model then knows what it costs. The
 * policy calls itself calibrated when no candidate it has not explored might
 * still win and could be tried within MaximumSlowdown.
 *
 * The budget is a token bucket: InitialExplorationFrames tokens, refilled by
 * ExplorationRate per frame up to the same cap; an exploration takes
 * FramesPerExploration tokens (its frame back, one frame more, takes none).
 * So at most
 * (InitialExplorationFrames + ExplorationRate * frames) *
 * (FramesPerExploration + 1) / FramesPerExploration frames are ever spent
 * exploring.
 *
 * GL-free; unit-tested with synthetic costs (Cxx-TestBrickCostLearning).
 *
 * @sa vtkBrickCostModel vtkBrickVertexVolumeMapper
 */
#ifndef vtkBrickCostExplorer_h
#define vtkBrickCostExplorer_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

#include <vector> // For the candidates

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickCostExplorer : public vtkObject
{
public:
  static vtkBrickCostExplorer* New();
  vtkTypeMacro(vtkBrickCostExplorer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * A candidate configuration as predicted for the next frame.
   */
  struct Candidate
  {
    bool Admissible = false;
    double Mean = -1.0;      // predicted frame cost (ms); < 0: unknown
    double Sd = 0.0;         // standard deviation of that prediction
    double SwitchCost = 0.0; // what the switching frame adds (ms)
    double Margin = 0.0;     // relative gain a switch to it must promise (besides Hysteresis)
  };

  ///@{
  /**
   * Policy settings (defaults): Hysteresis 0.03, Confidence 1.0 (standard
   * deviations), MaximumSlowdown 1.5, FramesPerExploration 2,
   * InitialExplorationFrames 8, ExplorationRate 0.05 per frame, SwitchHorizon
   * 30 frames. vtkBrickVertexVolumeMapper does not learn a configuration's
   * cost from the first frame after a change (that frame carries the
   * change's own cost), so there an exploration of one frame measures
   * nothing; the default 2 measures its second.
   */
  vtkSetClampMacro(Hysteresis, double, 0.0, 1.0);
  vtkGetMacro(Hysteresis, double);
  vtkSetClampMacro(Confidence, double, 0.0, 10.0);
  vtkGetMacro(Confidence, double);
  vtkSetClampMacro(MaximumSlowdown, double, 1.0, 1e6);
  vtkGetMacro(MaximumSlowdown, double);
  vtkSetClampMacro(FramesPerExploration, int, 1, 100);
  vtkGetMacro(FramesPerExploration, int);
  vtkSetClampMacro(InitialExplorationFrames, double, 0.0, 1000.0);
  vtkGetMacro(InitialExplorationFrames, double);
  vtkSetClampMacro(ExplorationRate, double, 0.0, 1.0);
  vtkGetMacro(ExplorationRate, double);
  vtkSetClampMacro(SwitchHorizon, double, 0.0, 1e6);
  vtkGetMacro(SwitchHorizon, double);
  ///@}

  /**
   * The candidate to render next, given the candidates (indices are the
   * caller's, stable between frames), the one in use (-1: none yet) and the
   * last frame's measured cost (ms; <= 0 unknown). Without `explore`, only
   * exploits (the prior model alone). Returns -1 if no candidate is
   * admissible.
   */
  int Choose(const std::vector<Candidate>& candidates, int current, double lastFrameMs,
    bool explore = true);

  /**
   * A frame was measured in `candidate` (clean: no switch, compile or cull in
   * it).
   */
  void RecordMeasurement(int candidate);

  /**
   * Something that changes what a sample costs changed: forget which
   * candidates were measured, so that they may be explored again.
   */
  void Refresh();

  /**
   * Forget everything (a new scene or context): the budget starts full.
   */
  void Reset();

  ///@{
  /**
   * What the last Choose() did, and counts since the last Reset().
   */
  vtkGetMacro(Exploring, bool);
  vtkGetMacro(Returning, bool);
  vtkGetMacro(Calibrated, bool);
  vtkGetMacro(NumberOfFrames, int);
  vtkGetMacro(NumberOfExplorationFrames, int);
  vtkGetMacro(NumberOfExplorations, int);
  vtkGetMacro(NumberOfSwitches, int);
  vtkGetMacro(NumberOfRefreshes, int);
  vtkGetMacro(Tokens, double);
  ///@}

protected:
  vtkBrickCostExplorer();
  ~vtkBrickCostExplorer() override;

  double Required(const Candidate& c) const;

  double Hysteresis = 0.03;
  double Confidence = 1.0;
  double MaximumSlowdown = 1.5;
  int FramesPerExploration = 2;
  double InitialExplorationFrames = 8.0;
  double ExplorationRate = 0.05;
  double SwitchHorizon = 30.0;

  double Tokens = 8.0;
  bool Exploring = false;
  bool Calibrated = false;
  int Explored = -1;       // the candidate being explored
  int Home = -1;           // the one in use before the exploration
  int ExplorationLeft = 0; // frames still to render in it
  bool Returning = false;
  std::vector<int> Measurements;  // per candidate, since the last Refresh()
  std::vector<char> ExploredSince; // per candidate, since the last Refresh()
  int NumberOfFrames = 0;
  int NumberOfExplorationFrames = 0;
  int NumberOfExplorations = 0;
  int NumberOfSwitches = 0;
  int NumberOfRefreshes = 0;

private:
  vtkBrickCostExplorer(const vtkBrickCostExplorer&) = delete;
  void operator=(const vtkBrickCostExplorer&) = delete;
};

#endif
