/**
 * @class   vtkBrickCostRegression
 * @brief   An online Bayesian linear model of a cost: y = sum_i b_i x_i, with
 *          its own uncertainty, refitted as observations come.
 *
 * Each term has a Gaussian prior (mean, standard deviation); observations
 * have relative noise (the noise of a measured time grows with the time),
 * estimated from the residuals themselves (starting at NoiseFraction); old
 * observations are forgotten geometrically (Forgetting per observation), so
 * that the model follows a device whose speed drifts. Coefficients are
 * costs: the fit keeps them non-negative (an active set: a term whose
 * unconstrained estimate is negative is fixed at 0). The clamp moves the
 * mean only: the covariance is that of every term not pinned, clamped ones
 * included, so a prediction that leans on a term the measurements cannot
 * tell apart from another stays as uncertain as it is. A pinned term keeps
 * the value it was pinned to and is not refitted.
 *
 * The absolute scale of a device is unknown before it is measured: with
 * SetPriorShape() the prior means are ratios, multiplied at the first
 * observation by the scale that makes the prior predict it (empirical
 * Bayes), unless SetPriorScale() gives the scale (a remembered device).
 *
 * Predictions give the mean and the standard deviation of the mean cost
 * (not of one noisy observation), from the posterior covariance.
 * GL-free; vtkBrickCostModel holds two (entry/exit and ray cast).
 *
 * @sa vtkBrickCostModel vtkBrickCostExplorer
 */
#ifndef vtkBrickCostRegression_h
#define vtkBrickCostRegression_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

#include <deque>  // For the recent observations
#include <utility> // For the recent observations
#include <vector> // For the terms

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickCostRegression : public vtkObject
{
public:
  static vtkBrickCostRegression* New();
  vtkTypeMacro(vtkBrickCostRegression, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Add a term whose prior is (ratio * scale, relativeSd * ratio * scale),
   * or, for ratio 0, mean 0 and standard deviation absoluteSd * (the first
   * observation) (an offset). Returns its index. Terms can be added at any
   * time (a new kind of sample); their prior joins the fit.
   */
  int AddTerm(double ratio, double relativeSd, double absoluteSd = 0.0);
  int GetNumberOfTerms() const { return static_cast<int>(this->Terms.size()); }

  /**
   * Set the prior scale (cost of one unit of ratio); until then the first
   * observation sets it. Negative: unknown.
   */
  void SetPriorScale(double scale);
  double GetPriorScale() const { return this->Scale; }

  /**
   * Replace a term's prior with an absolute one.
   */
  void SetTermPrior(int term, double mean, double sd);

  /**
   * Replace a term's prior shape (a remembered coefficient, as a ratio to
   * the scale, with its relative standard deviation).
   */
  void SetTermShape(int term, double ratio, double relativeSd);

  /**
   * The term's prior ratio (its fitted coefficient over the scale is what a
   * device remembers).
   */
  double GetTermRatio(int term) const;

  ///@{
  /**
   * Pin a term to a value (not refitted), or let it be fitted again.
   */
  void PinTerm(int term, double value);
  void UnpinTerm(int term);
  bool GetTermPinned(int term) const;
  ///@}

  ///@{
  /**
   * Relative noise of one observation before any residual is seen (default
   * 0.06), and the forgetting factor per observation (default 0.995).
   */
  vtkSetClampMacro(NoiseFraction, double, 1e-4, 10.0);
  vtkGetMacro(NoiseFraction, double);
  vtkSetClampMacro(Forgetting, double, 0.5, 1.0);
  vtkGetMacro(Forgetting, double);
  ///@}

  /**
   * Add an observation: the terms' values `x` (GetNumberOfTerms() of them)
   * and the measured cost `y` (> 0). Returns false (ignored) on bad input.
   */
  bool Observe(const double* x, double y);

  /**
   * Whether some observation had the term (a non-zero value).
   */
  bool GetTermObserved(int term) const;

  /**
   * Effective number of observations (after forgetting).
   */
  double GetNumberOfObservations() const { return this->Weight; }

  /**
   * The noise fraction estimated from the residuals (NoiseFraction until
   * there are some).
   */
  double GetEstimatedNoise() const;

  ///@{
  /**
   * The fitted coefficient of a term and its posterior standard deviation
   * (the prior's before any observation; 0 when pinned).
   */
  double GetCoefficient(int term);
  double GetCoefficientSd(int term);
  ///@}

  /**
   * Predicted mean cost for `x`, and (if sd) the standard deviation of that
   * mean. Before the scale is known, returns -1.
   */
  double Predict(const double* x, double* sd = nullptr);

  /**
   * The standard deviation of the predicted difference between two term
   * vectors (correlations included).
   */
  double PredictDifferenceSd(const double* a, const double* b);

  /**
   * Forget every observation (the priors stay; the scale too).
   */
  void Reset();

protected:
  vtkBrickCostRegression();
  ~vtkBrickCostRegression() override;

  struct Term
  {
    double Ratio = 1.0;
    double RelativeSd = 1.0;
    double AbsoluteSd = 0.0;
    bool Absolute = false; // SetTermPrior()
    double Mean = 0.0;     // absolute prior
    double Sd = 1.0;
    bool Pinned = false;
    double PinnedValue = 0.0;
  };

  void Solve();
  void SolveCovariance(const std::vector<double>& priorSd, double invNoise2);
  void PriorOf(int i, double& mean, double& sd) const;

  std::vector<Term> Terms;
  // Data part of the normal equations (forgotten geometrically).
  std::vector<double> XtX; // n x n
  std::vector<double> XtY; // n
  double Weight = 0.0;
  double Scale = -1.0;
  double FirstY = -1.0;
  double NoiseFraction = 0.06;
  double Forgetting = 0.995;
  double Noise = -1.0; // estimated from the residuals
  std::deque<std::pair<std::vector<double>, double>> Recent; // for the noise
  bool Solved = false;
  std::vector<double> Mean;       // posterior mean (clamped)
  std::vector<double> Covariance; // posterior covariance of the unpinned terms (n x n, 0 elsewhere)

private:
  vtkBrickCostRegression(const vtkBrickCostRegression&) = delete;
  void operator=(const vtkBrickCostRegression&) = delete;
};

#endif
