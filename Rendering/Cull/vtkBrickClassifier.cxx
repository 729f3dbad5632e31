#include "vtkBrickClassifier.h"

#include "vtkBrickVisibilityTable.h"
#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <limits>

vtkStandardNewMacro(vtkBrickClassifier);

//------------------------------------------------------------------------------
vtkBrickClassifier::vtkBrickClassifier() = default;
vtkBrickClassifier::~vtkBrickClassifier() = default;

//------------------------------------------------------------------------------
void vtkBrickClassifier::Reset(int rule)
{
  this->Rule = rule;
  this->Tests.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkBrickClassifier::AddTableTest(int component, vtkBrickVisibilityTable* table)
{
  if (!table || component < 0 || component > 3 ||
    this->GetNumberOfTests() >= MaximumNumberOfTests)
  {
    return false;
  }
  Test test;
  test.Component = component;
  test.Table = table;
  this->Tests.push_back(test);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickClassifier::AddIntervalTest(int component, double low, double high)
{
  if (component < 0 || component > 3 || this->GetNumberOfTests() >= MaximumNumberOfTests)
  {
    return false;
  }
  Test test;
  test.Component = component;
  test.Interval[0] = low;
  test.Interval[1] = high;
  this->Tests.push_back(test);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickClassifier::IsVisible(const double low[4], const double high[4]) const
{
  const double inf = std::numeric_limits<double>::infinity();
  for (const Test& test : this->Tests)
  {
    double lo = low[test.Component], hi = high[test.Component];
    switch (this->Rule)
    {
      case VALUE_INTERVALS:
        if (hi >= test.Interval[0] - IntervalTolerance && lo <= test.Interval[1] + IntervalTolerance)
        {
          return true;
        }
        continue;
      case OPACITY_UP_TO_HIGH:
        lo = -inf;
        break;
      case OPACITY_FROM_LOW:
        hi = inf;
        break;
      default:
        break;
    }
    if (test.Table && test.Table->IsRangeVisible(lo, hi))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkBrickClassifier::PackPrefixCounts(std::vector<float>& texels, int& width, int& rows) const
{
  width = 1;
  rows = 1;
  texels.assign(1, 0.0f);
  if (this->Rule == VALUE_INTERVALS || this->Tests.empty())
  {
    return;
  }
  for (const Test& test : this->Tests)
  {
    width = std::max(width, test.Table->GetWidth());
  }
  rows = this->GetNumberOfTests();
  texels.assign(static_cast<size_t>(width) * rows, 0.0f);
  for (int r = 0; r < rows; ++r)
  {
    const auto& prefix = this->Tests[r].Table->GetPrefixCounts();
    std::copy(prefix.begin(), prefix.end(), texels.begin() + static_cast<size_t>(r) * width);
  }
}

//------------------------------------------------------------------------------
void vtkBrickClassifier::SetUniforms(vtkShaderProgram* program, int prefixUnit) const
{
  int components[MaximumNumberOfTests] = {}, widths[MaximumNumberOfTests] = {},
      linear[MaximumNumberOfTests] = {};
  float tolerances[MaximumNumberOfTests] = {};
  float intervals[MaximumNumberOfTests][2] = {};
  const int n = this->GetNumberOfTests();
  for (int t = 0; t < n; ++t)
  {
    const Test& test = this->Tests[t];
    components[t] = test.Component;
    if (test.Table)
    {
      widths[t] = test.Table->GetWidth();
      linear[t] = test.Table->GetLinear() ? 1 : 0;
      tolerances[t] = static_cast<float>(vtkBrickVisibilityTable::TexelTolerance(widths[t]));
    }
    intervals[t][0] = static_cast<float>(test.Interval[0] - IntervalTolerance);
    intervals[t][1] = static_cast<float>(test.Interval[1] + IntervalTolerance);
  }
  program->SetUniformi("prefixCounts", prefixUnit);
  program->SetUniformi("visibilityRule", this->Rule);
  program->SetUniformi("numberOfTests", n);
  program->SetUniform1iv("testComponent", MaximumNumberOfTests, components);
  program->SetUniform1iv("tableWidth", MaximumNumberOfTests, widths);
  program->SetUniform1iv("linearLookup", MaximumNumberOfTests, linear);
  program->SetUniform1fv("texelTolerance", MaximumNumberOfTests, tolerances);
  program->SetUniform2fv("testInterval", MaximumNumberOfTests, intervals);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBrickClassifier::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  for (const Test& test : this->Tests)
  {
    if (test.Table)
    {
      time = std::max(time, test.Table->GetMTime());
    }
  }
  return time;
}

//------------------------------------------------------------------------------
void vtkBrickClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* names[] = { "any opacity in range", "opacity up to the high value",
    "opacity from the low value", "value intervals" };
  os << indent << "Rule: " << names[this->Rule] << "\n";
  for (const Test& test : this->Tests)
  {
    os << indent << "  component " << test.Component;
    if (this->Rule == VALUE_INTERVALS)
    {
      os << " interval [" << test.Interval[0] << ", " << test.Interval[1] << "]\n";
    }
    else
    {
      os << " table of " << test.Table->GetWidth() << " texels, "
         << test.Table->GetNumberOfNonZeroTexels() << " non-zero\n";
    }
  }
}
