#include "vtkSparseVolumeSource.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

vtkStandardNewMacro(vtkSparseVolumeSource);

namespace
{
// A deterministic hash in [0, 1).
double Hash(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t seed)
{
  std::uint32_t h = a * 73856093u ^ b * 19349663u ^ c * 83492791u ^ seed * 2654435761u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffffu) / double(0x1000000);
}

// Smooth inside-ness of a signed distance (negative inside), over ~1 voxel.
double Inside(double signedDistanceVoxels)
{
  return std::min(1.0, std::max(0.0, 0.5 - signedDistanceVoxels));
}

struct Blob
{
  double Center[3];
  double Radius;
  double Value;
};

// Engine phantom at a point (normalised coordinates u, voxel size `voxel` in
// normalised units along the smallest axis).
double Engine(double x, double y, double z, double voxel)
{
  auto box = [](double px, double py, double pz, const double lo[3], const double hi[3]) {
    const double dx = std::max(lo[0] - px, px - hi[0]);
    const double dy = std::max(lo[1] - py, py - hi[1]);
    const double dz = std::max(lo[2] - pz, pz - hi[2]);
    return std::max(dx, std::max(dy, dz));
  };
  auto cylinderZ = [](double px, double py, double cx, double cy, double r) {
    return std::sqrt((px - cx) * (px - cx) + (py - cy) * (py - cy)) - r;
  };
  const double blockLo[3] = { 0.14, 0.22, 0.12 }, blockHi[3] = { 0.86, 0.78, 0.58 };
  const double bores[2][2] = { { 0.34, 0.5 }, { 0.66, 0.5 } };
  const double boreRadius = 0.13, linerThickness = 0.028;

  double value = 0.0;
  // Aluminium block minus the bores, with a mild casting texture.
  double block = box(x, y, z, blockLo, blockHi);
  double bore = std::min(cylinderZ(x, y, bores[0][0], bores[0][1], boreRadius),
    cylinderZ(x, y, bores[1][0], bores[1][1], boreRadius));
  const double aluminium = Inside(std::max(block, -bore) / voxel);
  value = std::max(value, aluminium * (98.0 + 10.0 * std::sin(37.0 * x + 23.0 * y) * std::cos(29.0 * z)));
  // Steel liners: rings around the bores, as tall as the block.
  for (const auto& b : bores)
  {
    const double r = cylinderZ(x, y, b[0], b[1], boreRadius);
    const double ring = std::max(std::fabs(r + 0.5 * linerThickness) - 0.5 * linerThickness,
      std::max(blockLo[2] - z, z - blockHi[2]));
    value = std::max(value, Inside(ring / voxel) * 215.0);
  }
  // Four steel head bolts through the block, sticking out on top.
  const double boltX[2] = { 0.19, 0.81 }, boltY[2] = { 0.27, 0.73 };
  for (double bx : boltX)
  {
    for (double by : boltY)
    {
      const double d =
        std::max(cylinderZ(x, y, bx, by, 0.022), std::max(0.08 - z, z - 0.66));
      value = std::max(value, Inside(d / voxel) * 240.0);
    }
  }
  // A steel crankshaft along x under the block, with two throws.
  {
    const double shaft = std::sqrt((y - 0.5) * (y - 0.5) + (z - 0.07) * (z - 0.07)) - 0.035;
    const double ends = std::max(0.08 - x, x - 0.92);
    double d = std::max(shaft, ends);
    for (const auto& b : bores)
    {
      const double webLo[3] = { b[0] - 0.06, 0.44, 0.02 };
      const double webHi[3] = { b[0] + 0.06, 0.56, 0.14 };
      const double web = box(x, y, z, webLo, webHi);
      d = std::min(d, web);
    }
    value = std::max(value, Inside(d / voxel) * 245.0);
  }
  return value;
}
} // namespace

//------------------------------------------------------------------------------
vtkSparseVolumeSource::vtkSparseVolumeSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkSparseVolumeSource::~vtkSparseVolumeSource() = default;

//------------------------------------------------------------------------------
int vtkSparseVolumeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, std::max(this->Dimensions[0], 1) - 1, 0,
    std::max(this->Dimensions[1], 1) - 1, 0, std::max(this->Dimensions[2], 1) - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->OutputScalarType, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSparseVolumeSource::ExecuteDataWithInformation(vtkDataObject* outputObject, vtkInformation* outInfo)
{
  vtkImageData* output = this->AllocateOutputData(outputObject, outInfo);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("Cannot allocate the output scalars.");
    return;
  }
  scalars->SetName("density");
  int dims[3];
  output->GetDimensions(dims);
  const double longest = std::max(dims[0], std::max(dims[1], dims[2])) - 1.0;
  const double voxel = 1.0 / std::max(longest, 1.0);

  std::vector<Blob> blobs;
  if (this->Phantom == BLOBS)
  {
    for (int i = 0; i < this->NumberOfBlobs; ++i)
    {
      Blob b;
      for (int a = 0; a < 3; ++a)
      {
        b.Center[a] = 0.1 + 0.8 * Hash(i, a, 7, this->Seed);
      }
      b.Radius = 0.025 + 0.06 * Hash(i, 3, 11, this->Seed);
      b.Value = 120.0 + 135.0 * Hash(i, 4, 13, this->Seed);
      blobs.push_back(b);
    }
  }

  const vtkIdType slice = static_cast<vtkIdType>(dims[0]) * dims[1];
  const int phantom = this->Phantom;
  const std::uint32_t seed = static_cast<std::uint32_t>(this->Seed);
  const double scale = this->ValueScale, shift = this->ValueShift;
  void* values = scalars->GetVoidPointer(0);
  const int type = scalars->GetDataType();
  vtkSMPTools::For(0, dims[2], [&](vtkIdType z0, vtkIdType z1) {
    std::vector<double> row(dims[0]);
    for (vtkIdType k = z0; k < z1; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        // Normalised coordinates, equal units on all axes (longest axis 1).
        const double y = j * voxel, z = k * voxel;
        for (int i = 0; i < dims[0]; ++i)
        {
          const double x = i * voxel;
          double value = 12.0 * Hash(i, j, static_cast<std::uint32_t>(k), seed); // air noise
          if (phantom == ENGINE)
          {
            value = std::max(value, Engine(x, y, z, voxel));
          }
          row[i] = value;
        }
        for (const Blob& b : blobs)
        {
          // A blob reaches the points with d < radius + voxel: only the part
          // of the row within that (and a voxel to spare) is tested, with
          // the very test and values of the whole row (max is exact in any
          // order, so the volume is the same).
          const double reach = b.Radius + 2.0 * voxel;
          if (std::abs(y - b.Center[1]) >= reach || std::abs(z - b.Center[2]) >= reach)
          {
            continue;
          }
          const int i0 = std::max(0, static_cast<int>(std::floor((b.Center[0] - reach) / voxel)));
          const int i1 =
            std::min(dims[0] - 1, static_cast<int>(std::ceil((b.Center[0] + reach) / voxel)));
          for (int i = i0; i <= i1; ++i)
          {
            const double x = i * voxel;
            const double d = std::sqrt((x - b.Center[0]) * (x - b.Center[0]) +
              (y - b.Center[1]) * (y - b.Center[1]) + (z - b.Center[2]) * (z - b.Center[2]));
            if (d < b.Radius + voxel)
            {
              const double falloff = 1.0 - 0.4 * (d / b.Radius) * (d / b.Radius);
              row[i] = std::max(row[i], Inside((d - b.Radius) / voxel) * b.Value * falloff);
            }
          }
        }
        // As SetComponent would store them (a static_cast to the type).
        const vtkIdType first = k * slice + static_cast<vtkIdType>(j) * dims[0];
        switch (type)
        {
          vtkTemplateMacro(for (int i = 0; i < dims[0]; ++i) {
            static_cast<VTK_TT*>(values)[first + i] =
              static_cast<VTK_TT>(std::round(row[i]) * scale + shift);
          });
        }
      }
    }
  });
}

//------------------------------------------------------------------------------
void vtkSparseVolumeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Phantom: " << (this->Phantom == ENGINE ? "Engine" : "Blobs") << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " "
     << this->Spacing[2] << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " "
     << this->Origin[2] << "\n";
  os << indent << "OutputScalarType: " << this->OutputScalarType << "\n";
  os << indent << "ValueScale: " << this->ValueScale << "\n";
  os << indent << "ValueShift: " << this->ValueShift << "\n";
  os << indent << "NumberOfBlobs: " << this->NumberOfBlobs << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
