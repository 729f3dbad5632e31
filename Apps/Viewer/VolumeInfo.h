// VolumeInfo: the --info report, for people and for the reader tests.
//
//   format: nii
//   name: head.nii.gz
//   dimensions: 48 40 32
//   type: uint16
//   spacing: 0.5 0.75 1.25
//   origin: -3 4.5 10
//   pose: none                 (or the 16 values of a NIfTI rotation, row by row)
//   range: 0 65535
//   checksum: fnv1a64:0123456789abcdef
//
// The checksum is FNV-1a (64 bit) over the scalar array's bytes in VTK's point
// order (x fastest, y from the bottom), little-endian as in memory here.
#ifndef bvviewer_VolumeInfo_h
#define bvviewer_VolumeInfo_h

#include <cstdint>
#include <iosfwd>
#include <string>

class vtkDataArray;

namespace bvviewer
{

struct Volume;

class VolumeInfo
{
public:
  static std::uint64_t Checksum(vtkDataArray* scalars);
  static std::string ChecksumText(vtkDataArray* scalars);
  static void Print(const Volume& volume, std::ostream& os);
};

} // namespace bvviewer

#endif
