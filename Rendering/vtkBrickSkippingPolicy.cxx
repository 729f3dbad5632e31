#include "vtkBrickSkippingPolicy.h"

#include "vtkBrickClassifier.h"
#include "vtkBrickScalarMapping.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiVolume.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkTextureUnitManager.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkBrickSkippingPolicy);

namespace
{
const char* BlendModeName(int mode)
{
  switch (mode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "composite";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "maximum intensity";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "minimum intensity";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "average intensity";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "additive";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return "isosurface";
    case vtkVolumeMapper::SLICE_BLEND:
      return "slice";
    default:
      return "unknown";
  }
}

bool SupportedScalarType(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_SHORT:
    case VTK_SHORT:
    case VTK_FLOAT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_DOUBLE:
      return true;
    default:
      return false;
  }
}

// The shader compares in float: widen a value interval, given in table
// coordinates t = (x - r0) / (r1 - r0), by a few float ulps of the largest
// magnitude involved.
double IntervalWidening(double r0, double r1, double a, double b)
{
  const double big = std::max({ std::fabs(r0), std::fabs(r1), std::isfinite(a) ? std::fabs(a) : 0.0,
    std::isfinite(b) ? std::fabs(b) : 0.0 });
  const double ulp = big * std::numeric_limits<float>::epsilon();
  return 8.0 * ulp / std::max(r1 - r0, 1e-300) + vtkBrickClassifier::IntervalTolerance;
}

// Table coordinate of data value x for a component range [r0, r1], as VTK's
// average-intensity and isosurface code computes it.
double Normalised(double x, const double range[2])
{
  const double width = range[1] - range[0];
  return width != 0.0 ? (x - range[0]) / width : (x < range[0] ? -1e300 : 1e300);
}

// Merge sorted points into at most n intervals, filling the smallest gaps.
std::vector<std::pair<double, double>> MergeIntervals(std::vector<double> points, size_t n)
{
  std::sort(points.begin(), points.end());
  std::vector<std::pair<double, double>> intervals;
  for (double p : points)
  {
    intervals.emplace_back(p, p);
  }
  while (intervals.size() > n)
  {
    size_t best = 0;
    for (size_t i = 1; i + 1 < intervals.size(); ++i)
    {
      if (intervals[i + 1].first - intervals[i].second <
        intervals[best + 1].first - intervals[best].second)
      {
        best = i;
      }
    }
    intervals[best].second = intervals[best + 1].second;
    intervals.erase(intervals.begin() + best + 1);
  }
  return intervals;
}
// Whether cropping removes any region (VTK's flags: all 27 set keep everything).
bool CroppingActive(vtkOpenGLGPUVolumeRayCastMapper* mapper)
{
  return mapper->GetCropping() && (mapper->GetCroppingRegionFlags() & 0x7ffffff) != 0x7ffffff;
}
} // namespace

//------------------------------------------------------------------------------
vtkBrickSkippingPolicy::vtkBrickSkippingPolicy() = default;
vtkBrickSkippingPolicy::~vtkBrickSkippingPolicy() = default;

//------------------------------------------------------------------------------
std::string vtkBrickSkippingPolicy::CheckScene(vtkRenderer* ren, vtkVolume* vol,
  vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkImageData* input, vtkDataArray* scalars)
{
  if (!vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()))
  {
    return "not an OpenGL render window";
  }
  // Transform feedback drawn with glDrawTransformFeedback (GL 4.0 or
  // ARB_transform_feedback2), geometry shaders and depth clamping (GL 3.2).
  if (!(GLEW_VERSION_4_0 || (GLEW_VERSION_3_2 && GLEW_ARB_transform_feedback2)))
  {
    return "OpenGL context without transform feedback 2 or geometry shaders";
  }
  if (vtkMultiVolume::SafeDownCast(vol) || mapper->GetInputCount() != 1)
  {
    return "several inputs (vtkMultiVolume)";
  }
  if (!input)
  {
    return "input is not vtkImageData";
  }
  if (!scalars)
  {
    return "no scalars";
  }
  if (!SupportedScalarType(scalars->GetDataType()))
  {
    return std::string("scalar type ") + scalars->GetDataTypeAsString() +
      " is not rendered by VTK's mapper";
  }
  if (scalars->GetNumberOfComponents() > 4)
  {
    return "more than four components";
  }
  if (input->GetPointGhostArray() || input->GetCellGhostArray())
  {
    return "blanked points or cells";
  }
  const double* spacing = input->GetSpacing();
  if (spacing[0] < 0.0 || spacing[1] < 0.0 || spacing[2] < 0.0)
  {
    // VTK 9.2 flips texture coordinates by the sign of the spacing while its
    // proxy box spans the data's bounds; its image is not where the bricks lie.
    return "negative spacing";
  }
  vtkInformation* keys = vol->GetPropertyKeys();
  if (keys && keys->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    // e.g. vtkDualDepthPeelingPass peeling volumes: it re-derives every ray
    // segment in the ray-cast shader itself.
    return "another render pass edits the ray caster (depth peeling of volumes)";
  }
  if (mapper->GetRenderToImage())
  {
    return "RenderToImage";
  }
  if (mapper->GetUseDepthPass())
  {
    return "UseDepthPass";
  }
  if (mapper->GetMaskInput() && mapper->GetMaskType() == vtkGPUVolumeRayCastMapper::LabelMapMaskType)
  {
    return "label-map mask";
  }
  if (mapper->GetVolumetricScatteringBlending() > 0.0f)
  {
    return "volumetric scattering";
  }
  if (ren->GetSelector())
  {
    return "hardware selection";
  }
  return std::string();
}

//------------------------------------------------------------------------------
int vtkBrickSkippingPolicy::CountSuperclassTextures(
  vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper, int nc)
{
  // What vtkOpenGLGPUVolumeRayCastMapper 9.2 activates for one input: the
  // volume, its transfer-function tables (per component when independent),
  // the depth of opaque geometry, the jitter noise, a mask and its label
  // tables, the 2D transfer function's Y-axis array.
  vtkVolumeProperty* property = vol->GetProperty();
  const bool independent = property->GetIndependentComponents() && nc > 1;
  const int tables = independent ? nc : 1;
  int units = 2; // volume, depth
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    units += tables + (mapper->GetTransfer2DYAxisArray() ? 1 : 0);
  }
  else
  {
    units += 2 * tables + (property->HasGradientOpacity() ? tables : 0);
  }
  if (mapper->GetUseJittering())
  {
    ++units;
  }
  if (mapper->GetMaskInput())
  {
    units += mapper->GetMaskType() == vtkGPUVolumeRayCastMapper::LabelMapMaskType ? 3 : 1;
  }
  return units;
}

//------------------------------------------------------------------------------
std::string vtkBrickSkippingPolicy::CheckTextureUnits(
  vtkRenderer* ren, vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper, int nc)
{
  vtkVolumeProperty* property = vol->GetProperty();
  if (property->GetIndependentComponents() && nc > 1 &&
    property->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D && property->HasGradientOpacity(0))
  {
    // VTK 9.2 declares a gradient-opacity sampler for every component when
    // the first has a function, but fills only the tables of components that
    // have one: the others sample whatever their texture unit holds, which
    // this mapper's own textures would change.
    for (int c = 1; c < std::min(nc, 4); ++c)
    {
      if (!property->HasGradientOpacity(c))
      {
        return "independent components with gradient opacity on some of them (VTK 9.2 samples "
               "an unfilled gradient-opacity table)";
      }
    }
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkTextureUnitManager* units = window ? window->GetTextureUnitManager() : nullptr;
  if (!units)
  {
    return std::string();
  }
  // Units already taken by the passes around this render (e.g. depth peeling).
  int taken = 0;
  for (int u = 0; u < units->GetNumberOfTextureUnits(); ++u)
  {
    taken += units->IsAllocated(u) ? 1 : 0;
  }
  const int needed = taken + CountSuperclassTextures(vol, mapper, nc) + ExtraTextureUnits;
  if (needed > units->GetNumberOfTextureUnits())
  {
    std::ostringstream reason;
    reason << "too few texture units: VTK's ray caster and this mapper need " << needed << " of "
           << units->GetNumberOfTextureUnits();
    return reason.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkBrickSkippingPolicy::AddOpacityTests(
  Decision& d, vtkVolume* vol, vtkOpenGLGPUVolumeRayCastMapper* mapper, const double (*ranges)[2])
{
  vtkVolumeProperty* property = vol->GetProperty();
  const int nc = d.NumberOfComponents;
  const bool independent = property->GetIndependentComponents() && nc > 1;
  // (component tested, table index) as vtkVolumeInputHelper pairs them.
  std::vector<std::pair<int, int>> pairs;
  if (independent)
  {
    for (int c = 0; c < nc; ++c)
    {
      pairs.emplace_back(c, c);
    }
  }
  else
  {
    pairs.emplace_back(nc - 1, 0);
  }
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    if (nc != 1)
    {
      d.Reason = "2D transfer function with multi-component scalars";
      return;
    }
    vtkImageData* transfer = property->GetTransferFunction2D(0);
    if (!transfer || !transfer->GetPointData()->GetScalars() ||
      transfer->GetPointData()->GetScalars()->GetNumberOfComponents() != 4 ||
      transfer->GetPointData()->GetScalars()->GetDataType() != VTK_FLOAT)
    {
      d.Reason = "2D transfer function missing or not RGBA float";
      return;
    }
    Test test;
    test.Transfer2D = transfer;
    d.Tests.push_back(test);
    d.Observed.push_back(transfer);
    return;
  }
  for (const auto& pair : pairs)
  {
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity(pair.second);
    if (!opacity || opacity->GetSize() < 1)
    {
      d.Reason = "empty opacity function";
      return;
    }
    Test test;
    test.Component = pair.first;
    test.Opacity = opacity;
    if (mapper->GetScalarOpacityRangeType() == vtkGPUVolumeRayCastMapper::NATIVE)
    {
      opacity->GetRange(test.TableRange);
    }
    else
    {
      test.TableRange[0] = ranges[pair.first][0];
      test.TableRange[1] = ranges[pair.first][1];
    }
    d.Tests.push_back(test);
    d.Observed.push_back(opacity);
  }
}

//------------------------------------------------------------------------------
vtkBrickSkippingPolicy::Decision vtkBrickSkippingPolicy::Decide(vtkRenderer* ren, vtkVolume* vol,
  vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkImageData* input, vtkDataArray* scalars,
  int cellFlag, const double (*ranges)[2])
{
  Decision d;
  d.Reason = this->CheckScene(ren, vol, mapper, input, scalars);
  if (!d.Reason.empty())
  {
    return d;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (cellFlag != 1 && (dims[0] == 1 || dims[1] == 1 || dims[2] == 1))
  {
    // VTK's box has no depth along that axis: a ray takes a sample or none,
    // and where it does depends on float rounding the bricks cannot follow.
    d.Reason = "a volume one point thick (its box has no depth: nothing to skip)";
    return d;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  const int nc = scalars->GetNumberOfComponents();
  const bool independent = property->GetIndependentComponents() && nc > 1;
  d.NumberOfComponents = nc;
  d.CellScalars = cellFlag == 1;
  d.Linear = property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  // vtkOpenGLGPUVolumeRayCastMapper applies the texture's scale and bias in
  // the shader for 1 and 2 components or independent ones, not otherwise.
  d.ScaledComponents = nc == 1 || nc == 2 || independent;
  if (!independent && nc == 3)
  {
    d.Reason = "dependent three-component (RGB) scalars";
    return d;
  }
  d.Reason = this->CheckTextureUnits(ren, vol, mapper, nc);
  if (!d.Reason.empty())
  {
    return d;
  }
  for (int c = 0; c < std::min(nc, 4); ++c)
  {
    if (!vtkBrickScalarMapping::ScaleIsFinite(scalars->GetDataType(), ranges[c], d.ScaledComponents))
    {
      std::ostringstream reason;
      reason << "the range of component " << c << " (" << ranges[c][0] << ", " << ranges[c][1]
             << " in float) gives VTK's texture a scale or bias that is not a finite float";
      d.Reason = reason.str();
      return d;
    }
  }

  const int blend = mapper->GetBlendMode();
  switch (blend)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
    case vtkVolumeMapper::ADDITIVE_BLEND:
      d.Rule = vtkBrickClassifier::ANY_OPACITY;
      d.EmptyRays = blend == vtkVolumeMapper::ADDITIVE_BLEND ? ONE_SAMPLE : DISCARD;
      this->AddOpacityTests(d, vol, mapper, ranges);
      break;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      if (nc > 1 && !independent)
      {
        d.Reason = std::string(BlendModeName(blend)) + " with dependent components";
        return d;
      }
      // VTK 9.2's minimum intensity with independent components keeps the
      // per-component maximum (its comparison is reversed).
      d.Rule = (blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND || independent)
        ? vtkBrickClassifier::OPACITY_UP_TO_HIGH
        : vtkBrickClassifier::OPACITY_FROM_LOW;
      d.EmptyRays = DISCARD;
      d.KeepRayEnd = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
      for (int c = 0; c < nc && c < 4; ++c)
      {
        d.KeepRayEnd = d.KeepRayEnd || property->HasGradientOpacity(c);
      }
      this->AddOpacityTests(d, vol, mapper, ranges);
      if (d.Reason.empty() && blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND && independent &&
        CroppingActive(mapper))
      {
        // VTK starts the (reversed) search at the top of the range: a ray
        // without an uncropped sample is coloured by the functions there,
        // and one whose uncropped samples all lie in culled bricks would be
        // too once they are skipped. (Maximum intensity starts at the bottom,
        // and minimum intensity of one component at the top; where the
        // function is not transparent there, no brick is culled.)
        // (The top of the table and of the data, and a texel below: the
        // texel the filtering reads there.)
        for (const Test& test : d.Tests)
        {
          const double texel = (test.TableRange[1] - test.TableRange[0]) / 1024.0;
          bool opaque = false;
          for (double top : { test.TableRange[1], ranges[test.Component][1] })
          {
            opaque = opaque ||
              (test.Opacity && (test.Opacity->GetValue(top) > 0.0 || test.Opacity->GetValue(top - texel) > 0.0));
          }
          if (opaque)
          {
            d.Reason = "independent minimum intensity with cropping, not transparent at the top "
                       "of the range (VTK colours a ray without an uncropped sample there)";
            return d;
          }
        }
      }
      break;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
    {
      d.Rule = vtkBrickClassifier::VALUE_INTERVALS;
      d.EmptyRays = independent ? ONE_SAMPLE : DISCARD;
      const double* limits = mapper->GetAverageIPScalarRange();
      const int tested = independent ? nc : 1;
      for (int c = 0; c < tested; ++c)
      {
        Test test;
        test.Component = c;
        const double widen = IntervalWidening(ranges[c][0], ranges[c][1], limits[0], limits[1]);
        test.Interval[0] = Normalised(limits[0], ranges[c]) - widen;
        test.Interval[1] = Normalised(limits[1], ranges[c]) + widen;
        d.Tests.push_back(test);
      }
      break;
    }
    case vtkVolumeMapper::ISOSURFACE_BLEND:
    {
      vtkContourValues* contours = property->GetIsoSurfaceValues();
      const int n = contours->GetNumberOfContours();
      if (n == 0)
      {
        d.Reason = "isosurface mode without contour values (nothing is rendered)";
        return d;
      }
      if (CroppingActive(mapper))
      {
        d.Reason = "isosurface with cropping (VTK starts a ray's contour search on its first "
                   "sample, cropped or not)";
        return d;
      }
      // VTK normalises the contour values by component 0's range in float,
      // (v - r0) / (r1 - r0): where that is not finite (a range of one float
      // value: 0 / 0 or v / 0; or an overflow) its contour search compares
      // samples with NaN or an infinity, which no interval of values stands
      // for.
      {
        const float r0 = static_cast<float>(ranges[0][0]);
        const float width = static_cast<float>(ranges[0][1]) - r0;
        for (int i = 0; i < n; ++i)
        {
          const float v = static_cast<float>(contours->GetValue(i));
          if (!(width != 0.0f) || !std::isfinite(width) || !std::isfinite((v - r0) / width))
          {
            std::ostringstream reason;
            reason << "isosurface value " << contours->GetValue(i)
                   << " normalised by the scalar range (" << ranges[0][0] << ", " << ranges[0][1]
                   << ") is not finite in float (VTK's contour search then compares with NaN or "
                      "an infinity)";
            d.Reason = reason.str();
            return d;
          }
        }
      }
      d.Rule = vtkBrickClassifier::VALUE_INTERVALS;
      d.EmptyRays = DISCARD;
      // VTK tests the component with the largest weight (independent) or the
      // first, against values normalised by component 0's range.
      int tested = 0;
      if (independent)
      {
        for (int c = 1; c < nc; ++c)
        {
          if (property->GetComponentWeight(c) > property->GetComponentWeight(tested))
          {
            tested = c;
          }
        }
      }
      std::vector<double> values;
      double widen = 0.0;
      for (int i = 0; i < n; ++i)
      {
        const double v = contours->GetValue(i);
        values.push_back(Normalised(v, ranges[0]));
        widen = std::max(widen, IntervalWidening(ranges[0][0], ranges[0][1], v, v));
      }
      for (const auto& interval : MergeIntervals(values, vtkBrickClassifier::MaximumNumberOfTests))
      {
        Test test;
        test.Component = tested;
        test.Interval[0] = interval.first - widen;
        test.Interval[1] = interval.second + widen;
        d.Tests.push_back(test);
      }
      d.Observed.push_back(contours);
      break;
    }
    default:
      d.Reason = std::string("blend mode ") + BlendModeName(blend) + " has no exact skipping rule";
      return d;
  }
  if (!d.Reason.empty())
  {
    return d;
  }

  std::ostringstream key;
  key << std::setprecision(17) << d.Rule << ' ' << d.EmptyRays << ' ' << d.Linear << ' ' << nc
      << ' ' << d.ScaledComponents << ' ' << d.CellScalars;
  for (const Test& t : d.Tests)
  {
    key << " | " << t.Component << ' ' << t.Opacity << ' '
        << (t.Opacity ? t.Opacity->GetMTime() : 0) << ' ' << t.Transfer2D << ' '
        << (t.Transfer2D ? t.Transfer2D->GetMTime() : 0) << ' ' << t.Interval[0] << ' '
        << t.Interval[1] << ' ' << t.TableRange[0] << ' ' << t.TableRange[1];
  }
  d.Key = key.str();
  return d;
}

//------------------------------------------------------------------------------
void vtkBrickSkippingPolicy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
