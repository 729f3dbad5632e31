// VolumeReader: what the viewer shows, read into a vtkImageData.
//
// One entry point, Read(), dispatches on the request: no path gives the
// generated demo volume (vtkSparseVolumeSource); otherwise the format is taken
// from --format or detected from the path (extension, or a folder's contents):
//
//   .vti                       vtkXMLImageDataReader
//   .mha .mhd                  vtkMetaImageReader
//   .nrrd .nhdr                vtkNrrdReader
//   .nii .nii.gz               vtkNIFTIImageReader (qform/sform placement)
//   .raw (needs --raw)         vtkImageReader2 with the layout of --raw DIMSxTYPE
//   .tif .tiff, slice folder   SliceStackReader (OpenImageIO)
//   DICOM folder               vtkDICOMImageReader (a folder with .dcm/.ima files or
//                              files starting with the DICM preamble)
//
// Placement: origin and spacing as the file says (--origin and --spacing
// override them); a NIfTI sform (or else qform) that is a pure shift becomes
// the origin, one with a rotation the Pose. DICOM keeps vtkDICOMImageReader's
// (and ParaView's) conventions: rows bottom to top, slices in decreasing
// position, origin 0.
//
// Every failure (missing or unreadable file, a raw file whose size does not
// match its layout, a corrupt header, an empty or 2-D result) comes back as a
// message; VTK's own error output during reading is captured and folded into
// that message rather than printed.
#ifndef bvviewer_VolumeReader_h
#define bvviewer_VolumeReader_h

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;
class vtkMatrix4x4;

namespace bvviewer
{

/// What to read (filled from the command line).
struct VolumeRequest
{
  std::string Path;         // file or folder; empty: the generated demo volume
  std::string Format;       // "" (detect) or one of VolumeReader::Formats()
  std::string RawLayout;    // --raw DIMSxTYPE, e.g. 256x256x128xuint8
  bool RawBigEndian = false; // --endian big
  long long RawHeaderBytes = 0;
  bool HasSpacing = false; // --spacing overrides the file's spacing
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  bool HasOrigin = false; // --origin overrides the file's origin
  double Origin[3] = { 0.0, 0.0, 0.0 };
  int DemoDimensions[3] = { 128, 128, 96 };
  std::string DemoPhantom = "engine"; // engine or blobs
};

/// What was read.
struct Volume
{
  vtkSmartPointer<vtkImageData> Image; // one-component point scalars, >= 2 points per axis
  /// Placement beyond origin and spacing (a NIfTI qform/sform with a rotation),
  /// for vtkProp3D::SetUserMatrix; nullptr when origin and spacing say it all.
  vtkSmartPointer<vtkMatrix4x4> Pose;
  std::string Format; // the reader used (one of Formats(), or "demo")
  std::string Name;   // file name, or a description of the generated volume
};

/// A raw file's layout, parsed from DIMSxTYPE.
struct RawLayout
{
  int Dimensions[3] = { 0, 0, 0 };
  int ScalarType = 0; // VTK_UNSIGNED_CHAR, ...
  int ValueSize = 0;  // bytes per voxel
};

class VolumeReader
{
public:
  /// Read the volume. Returns false with a message in `error` on failure.
  static bool Read(const VolumeRequest& request, Volume& volume, std::string& error);

  /// The format of `path`: one of Formats(), or "" with a message in `error`.
  static std::string DetectFormat(const std::string& path, std::string& error);

  /// "vti mha nrrd nii dicom raw slices".
  static const char* Formats();

  /// Parse DIMSxTYPE (e.g. 256x256x128xuint8; types uint8 int8 uint16 int16
  /// uint32 int32 float32/float float64/double).
  static bool ParseRawLayout(const std::string& text, RawLayout& layout, std::string& error);

  /// The voxel type names ParseRawLayout accepts and VolumeInfo prints.
  static const char* TypeName(int vtkScalarType);
};

} // namespace bvviewer

#endif
