// The GPU cull equals an independent oracle built from what VTK's own ray
// caster uses, read back from it after a render:
//   - its opacity table texture (VTK's width, range and contents), read with
//     glGetTexImage, and the filtering it was given (the property's);
//   - its volume texture's scale and bias (vtkVolumeTexture::Scale/Bias);
//   - per brick, min and max over the brick's points plus a one-voxel apron,
//     computed here by brute force;
//   - the texel-touch rule: a lookup at t reads texels floor(t*W - 0.5) and
//     the next (linear) or floor(t*W) (nearest), clamped to the table; a
//     brick can be non-transparent iff some texel a value in its range
//     touches is non-zero.
// Cases: random volumes of four scalar types, random opacity functions
// (bands, decreasing, several zero gaps), steps placed exactly on a brick's
// maximum and on a brick's minimum, linear and nearest interpolation, two
// brick sizes. The GPU may keep a brick the oracle drops only where a range
// end lies within the cull's float tolerance of a texel boundary (reported;
// expected none); it must never drop a brick the oracle keeps.
#include "bvTestRendering.h"

#include "vtkBrickVertexVolumeMapper.h"
#include "vtkBrickVisibilityTable.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLVolumeLookupTables.h>
#include <vtkOpenGLVolumeOpacityTable.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeInputHelper.h>
#include <vtkVolumeProperty.h>
#include <vtkVolumeTexture.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace
{
const int Dims[3] = { 41, 37, 29 };

// What the texture unit returns for a stored value (GL's unorm/snorm rules).
double TextureValue(int type, double v)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      return v / 255.0;
    case VTK_UNSIGNED_SHORT:
      return v / 65535.0;
    case VTK_SHORT:
      return std::max(v / 32767.0, -1.0);
    default:
      return v;
  }
}

vtkSmartPointer<vtkImageData> RandomVolume(int type, std::mt19937& rng)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Dims[0], Dims[1], Dims[2]);
  image->AllocateScalars(type, 1);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  double lo = 0, hi = 255;
  if (type == VTK_SHORT)
  {
    lo = -20000;
    hi = 20000;
  }
  else if (type == VTK_UNSIGNED_SHORT)
  {
    hi = 60000;
  }
  else if (type == VTK_FLOAT)
  {
    lo = -3.5;
    hi = 7.25;
  }
  // Smooth blobs plus noise, mostly near the low end (sparse).
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double centres[6][4];
  for (auto& c : centres)
  {
    c[0] = u(rng) * Dims[0];
    c[1] = u(rng) * Dims[1];
    c[2] = u(rng) * Dims[2];
    c[3] = 3 + 6 * u(rng);
  }
  for (int k = 0; k < Dims[2]; ++k)
  {
    for (int j = 0; j < Dims[1]; ++j)
    {
      for (int i = 0; i < Dims[0]; ++i)
      {
        double f = 0.05 * u(rng);
        for (auto& c : centres)
        {
          const double d = std::sqrt((i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) +
            (k - c[2]) * (k - c[2]));
          f = std::max(f, 1.0 - d / c[3]);
        }
        double v = lo + f * (hi - lo);
        if (type != VTK_FLOAT)
        {
          v = std::round(v);
        }
        s->SetComponent((static_cast<vtkIdType>(k) * Dims[1] + j) * Dims[0] + i, 0, v);
      }
    }
  }
  return image;
}

struct BrickRange
{
  double Min, Max;
};

std::vector<BrickRange> BruteForceRanges(vtkImageData* image, int brick, int grid[3])
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (int a = 0; a < 3; ++a)
  {
    grid[a] = std::max(1, (Dims[a] - 1 + brick - 1) / brick);
  }
  std::vector<BrickRange> out;
  for (int bk = 0; bk < grid[2]; ++bk)
  {
    for (int bj = 0; bj < grid[1]; ++bj)
    {
      for (int bi = 0; bi < grid[0]; ++bi)
      {
        BrickRange r{ 1e300, -1e300 };
        const int b[3] = { bi, bj, bk };
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::max(0, b[a] * brick - 1);
          hi[a] = std::min(Dims[a] - 1, (b[a] + 1) * brick + 1);
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
        {
          for (int j = lo[1]; j <= hi[1]; ++j)
          {
            for (int i = lo[0]; i <= hi[0]; ++i)
            {
              const double v =
                s->GetComponent((static_cast<vtkIdType>(k) * Dims[1] + j) * Dims[0] + i, 0);
              r.Min = std::min(r.Min, v);
              r.Max = std::max(r.Max, v);
            }
          }
        }
        out.push_back(r);
      }
    }
  }
  return out;
}
} // namespace

int TestBrickCullOracle(int, char*[])
{
  // Random functions with close points make VTK clamp its table width (and
  // warn); that is VTK's own table, which the oracle reads back.
  bvtest::OutputCapture output;
  auto window = bvtest::NewRenderWindow(96, 96);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkBrickVertexVolumeMapper> mapper;
  mapper->SetAutoAdjustSampleDistances(0);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  property->SetColor(color);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);

  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int cases = 0, failures = 0, tolerated = 0;
  long bricksChecked = 0;
  const int types[4] = { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT, VTK_FLOAT };
  for (int type : types)
  {
    auto image = RandomVolume(type, rng);
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    mapper->SetInputData(image);
    renderer->ResetCamera();
    for (int brick : { 4, 7 })
    {
      mapper->SetBrickSize(brick);
      int grid[3];
      const std::vector<BrickRange> ranges = BruteForceRanges(image, brick, grid);
      for (int fn = 0; fn < 10; ++fn)
      {
        const bool linear = (fn % 2) == 0;
        property->SetInterpolationType(linear ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
        vtkNew<vtkPiecewiseFunction> opacity;
        const BrickRange& pick = ranges[static_cast<size_t>(u(rng) * ranges.size())];
        const double eps = type == VTK_FLOAT ? 1e-4 : 1.0;
        if (fn < 2)
        {
          // A step exactly on a brick's maximum: 0 below it, 0.7 from it on.
          opacity->AddPoint(range[0], 0.0);
          opacity->AddPoint(pick.Max - eps, 0.0);
          opacity->AddPoint(pick.Max, 0.7);
          opacity->AddPoint(range[1], 0.7);
        }
        else if (fn < 4)
        {
          // A step down exactly on a brick's minimum: 0.5 up to it, 0 above.
          opacity->AddPoint(range[0], 0.5);
          opacity->AddPoint(pick.Min, 0.5);
          opacity->AddPoint(pick.Min + eps, 0.0);
          opacity->AddPoint(range[1], 0.0);
        }
        else
        {
          // Random: bands, decreasing parts and zero gaps.
          const int n = 2 + static_cast<int>(u(rng) * 6);
          for (int p = 0; p < n; ++p)
          {
            const double x = range[0] + u(rng) * (range[1] - range[0]);
            opacity->AddPoint(x, u(rng) < 0.5 ? 0.0 : u(rng));
          }
          opacity->AddPoint(range[0], 0.0);
          opacity->AddPoint(range[1], u(rng) < 0.5 ? 0.0 : 0.3);
        }
        property->SetScalarOpacity(opacity);
        window->Render();
        ++cases;
        const std::string reason = mapper->GetFallbackReason();
        if (!mapper->GetSkippingActive() && reason.find("every brick is visible") == std::string::npos)
        {
          std::cerr << "ERROR: no cull ran: " << reason << "\n";
          return 1;
        }

        // VTK's own table and texture mapping, as the ray caster used them.
        auto& input = mapper->AssembledInputs.begin()->second;
        vtkVolumeTexture* texture = input.Texture;
        vtkOpenGLVolumeOpacityTable* table = input.OpacityTables->GetTable(0);
        const int width = table->GetTextureWidth();
        std::vector<float> values(width);
        vtkOpenGLRenderWindow::SafeDownCast(window)->MakeCurrent();
        table->Activate();
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, values.data());
        table->Deactivate();
        const float scale = texture->Scale[0], bias = texture->Bias[0];

        vtkNew<vtkIntArray> kept;
        mapper->GetVisibleBrickIndices(kept);
        std::set<std::tuple<int, int, int>> gpu;
        for (vtkIdType i = 0; i < kept->GetNumberOfTuples(); ++i)
        {
          gpu.insert(std::make_tuple(kept->GetValue(3 * i), kept->GetValue(3 * i + 1),
            kept->GetValue(3 * i + 2)));
        }
        const double tolerance = vtkBrickVisibilityTable::TexelTolerance(width);
        int missing = 0, extra = 0, ambiguous = 0;
        for (int b = 0; b < static_cast<int>(ranges.size()); ++b)
        {
          const double t0 = TextureValue(type, ranges[b].Min) * scale + bias;
          const double t1 = TextureValue(type, ranges[b].Max) * scale + bias;
          const double u0 = linear ? t0 * width - 0.5 : t0 * width;
          const double u1 = linear ? t1 * width - 0.5 : t1 * width;
          const int first = std::min(std::max(static_cast<int>(std::floor(u0)), 0), width - 1);
          const int last = std::min(
            std::max(static_cast<int>(linear ? std::ceil(u1) : std::floor(u1)), 0), width - 1);
          bool visible = false;
          for (int texel = first; texel <= last && !visible; ++texel)
          {
            visible = values[texel] != 0.0f;
          }
          const bool onBoundary =
            std::fabs(u0 - std::round(u0)) < tolerance || std::fabs(u1 - std::round(u1)) < tolerance;
          const auto key = std::make_tuple(b % grid[0], (b / grid[0]) % grid[1], b / (grid[0] * grid[1]));
          const bool kept3 = gpu.count(key) > 0;
          if (visible && !kept3)
          {
            ++missing;
          }
          else if (!visible && kept3)
          {
            onBoundary ? ++ambiguous : ++extra;
          }
          ++bricksChecked;
        }
        tolerated += ambiguous;
        if (missing || extra)
        {
          std::cerr << "ERROR: case " << cases << " (type " << type << ", brick " << brick
                    << ", function " << fn << (linear ? ", linear" : ", nearest") << "): "
                    << missing << " visible bricks culled, " << extra
                    << " transparent bricks kept\n";
          ++failures;
        }
      }
    }
  }
  for (const std::string& m : output.Unexpected({ "does not support the required texture size" }))
  {
    std::cerr << "ERROR: unexpected VTK output: " << m << "\n";
    ++failures;
  }
  std::cout << cases << " cull cases, " << bricksChecked << " bricks checked against VTK's own "
            << "opacity table: " << failures << " failing cases, " << tolerated
            << " bricks kept within the float tolerance of a texel boundary\n";
  return failures ? 1 : 0;
}
