#include "VolumeInfo.h"

#include "VolumeReader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>

#include <cstdio>
#include <ostream>

namespace bvviewer
{

//------------------------------------------------------------------------------
std::uint64_t VolumeInfo::Checksum(vtkDataArray* scalars)
{
  std::uint64_t hash = 0xcbf29ce484222325ull;
  if (!scalars)
  {
    return hash;
  }
  const auto* bytes = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  const size_t n = static_cast<size_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize();
  for (size_t i = 0; i < n; ++i)
  {
    hash ^= bytes[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

//------------------------------------------------------------------------------
std::string VolumeInfo::ChecksumText(vtkDataArray* scalars)
{
  char text[32];
  std::snprintf(text, sizeof(text), "fnv1a64:%016llx",
    static_cast<unsigned long long>(Checksum(scalars)));
  return text;
}

//------------------------------------------------------------------------------
void VolumeInfo::Print(const Volume& volume, std::ostream& os)
{
  vtkImageData* image = volume.Image;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dims[3];
  image->GetDimensions(dims);
  double range[2];
  scalars->GetRange(range, 0);
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  const auto precise = os.precision(17);
  os << "format: " << volume.Format << "\n";
  os << "name: " << volume.Name << "\n";
  os << "dimensions: " << dims[0] << " " << dims[1] << " " << dims[2] << "\n";
  os << "type: " << VolumeReader::TypeName(scalars->GetDataType()) << "\n";
  os << "spacing: " << spacing[0] << " " << spacing[1] << " " << spacing[2] << "\n";
  os << "origin: " << origin[0] << " " << origin[1] << " " << origin[2] << "\n";
  os << "pose:";
  if (volume.Pose)
  {
    for (int i = 0; i < 16; ++i)
    {
      os << " " << volume.Pose->GetElement(i / 4, i % 4);
    }
  }
  else
  {
    os << " none";
  }
  os << "\n";
  os << "range: " << range[0] << " " << range[1] << "\n";
  os << "checksum: " << ChecksumText(scalars) << "\n";
  os.precision(precise);
}

} // namespace bvviewer
