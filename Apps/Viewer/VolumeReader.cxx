#include "VolumeReader.h"

#include "SliceStackReader.h"

#include <vtkAlgorithm.h>
#include <vtkDICOMImageReader.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageExtractComponents.h>
#include <vtkImageReader2.h>
#include <vtkLogger.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkPointData.h>
#include <vtkSparseVolumeSource.h>
#include <vtkStringOutputWindow.h>
#include <vtkType.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace bvviewer
{

namespace
{

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/**
 * Everything VTK prints while alive goes into a string instead of the
 * terminal (vtkOutputWindow, vtkLogger's stderr sink, and std::cout/cerr,
 * where libraries bundled with VTK such as MetaIO print), so that a reader's
 * complaints become part of the viewer's one message.
 */
class ScopedVTKOutputCapture
{
public:
  ScopedVTKOutputCapture()
  {
    this->Previous = vtkOutputWindow::GetInstance();
    this->Previous->Register(nullptr);
    vtkOutputWindow::SetInstance(this->Window);
    this->Verbosity = vtkLogger::GetCurrentVerbosityCutoff();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    this->Cout = std::cout.rdbuf(this->Streams.rdbuf());
    this->Cerr = std::cerr.rdbuf(this->Streams.rdbuf());
  }
  ~ScopedVTKOutputCapture()
  {
    std::cout.rdbuf(this->Cout);
    std::cerr.rdbuf(this->Cerr);
    vtkLogger::SetStderrVerbosity(this->Verbosity);
    vtkOutputWindow::SetInstance(this->Previous);
    this->Previous->UnRegister(nullptr);
  }
  ScopedVTKOutputCapture(const ScopedVTKOutputCapture&) = delete;
  ScopedVTKOutputCapture& operator=(const ScopedVTKOutputCapture&) = delete;

  /// Whether VTK reported an error, or a reader said it read less data than
  /// the header promised (some report that as a warning only, or on stderr).
  bool HasErrors()
  {
    const std::string text = this->Window->GetOutput() + "\n" + this->Streams.str();
    for (const char* marker :
      { "ERROR: In ", "File operation failed", "not read completely", "Premature EOF" })
    {
      if (text.find(marker) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }

  /// The messages, one line each, without VTK's "ERROR: In file, line N"
  /// headers, object addresses and the executive's request dumps.
  std::string Messages()
  {
    std::istringstream in(this->Window->GetOutput() + "\n" + this->Streams.str());
    std::string line, out;
    bool header = false;
    while (std::getline(in, line))
    {
      const bool isHeader = line.rfind("ERROR: In ", 0) == 0 ||
        line.rfind("Warning: In ", 0) == 0 || line.rfind("Generic Warning: In ", 0) == 0;
      if (isHeader || line.empty() || !(header || out.empty()) || std::isspace(line[0]) ||
        line.find("returned failure for request") != std::string::npos)
      {
        header = isHeader;
        continue;
      }
      header = false;
      // "vtkMetaImageReader (0x55d0c...): message" -> "vtkMetaImageReader: message"
      const auto open = line.find(" (0x");
      const auto close = open == std::string::npos ? open : line.find("): ", open);
      if (close != std::string::npos)
      {
        line = line.substr(0, open) + line.substr(close + 1);
      }
      if (out.find(line) == std::string::npos)
      {
        out += (out.empty() ? "" : "; ") + line;
      }
    }
    return out;
  }

private:
  vtkNew<vtkStringOutputWindow> Window;
  std::ostringstream Streams;
  std::streambuf* Cout = nullptr;
  std::streambuf* Cerr = nullptr;
  vtkOutputWindow* Previous = nullptr;
  vtkLogger::Verbosity Verbosity = vtkLogger::VERBOSITY_WARNING;
};

/// Runs the reader; false (with VTK's messages) if it reported an error.
bool Update(vtkAlgorithm* reader, ScopedVTKOutputCapture& capture, std::string& error)
{
  reader->Update();
  const std::string messages = capture.Messages();
  if (reader->GetErrorCode() != 0 || capture.HasErrors())
  {
    error = messages.empty() ? std::string("the reader failed") : messages;
    return false;
  }
  if (!messages.empty())
  {
    std::clog << "brickvertex-viewer: warning: " << messages << "\n";
  }
  return true;
}

bool IsReadableFile(const std::string& path, std::string& error)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
  {
    error = "no such file or folder";
    return false;
  }
  if (fs::is_directory(path, ec))
  {
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.good())
  {
    error = "cannot open the file (permissions?)";
    return false;
  }
  return true;
}

bool HasDICOMMagic(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary);
  char magic[4] = { 0, 0, 0, 0 };
  in.seekg(128);
  in.read(magic, 4);
  return in.good() && std::string(magic, 4) == "DICM";
}

/// Whether the rotation part of `m` is the identity (placement is only a shift).
bool IsTranslationOnly(vtkMatrix4x4* m)
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(m->GetElement(r, c) - (r == c ? 1.0 : 0.0)) > 1e-9)
      {
        return false;
      }
    }
  }
  return m->GetElement(3, 0) == 0 && m->GetElement(3, 1) == 0 && m->GetElement(3, 2) == 0 &&
    m->GetElement(3, 3) == 1;
}

struct TypeEntry
{
  const char* Name;
  int Type;
  int Size;
};

const std::vector<TypeEntry>& Types()
{
  static const std::vector<TypeEntry> types = {
    { "uint8", VTK_UNSIGNED_CHAR, 1 },
    { "int8", VTK_SIGNED_CHAR, 1 },
    { "uint16", VTK_UNSIGNED_SHORT, 2 },
    { "int16", VTK_SHORT, 2 },
    { "uint32", VTK_UNSIGNED_INT, 4 },
    { "int32", VTK_INT, 4 },
    { "float32", VTK_FLOAT, 4 },
    { "float", VTK_FLOAT, 4 },
    { "float64", VTK_DOUBLE, 8 },
    { "double", VTK_DOUBLE, 8 },
  };
  return types;
}

//------------------------------------------------------------------------------
// One function per format; each fills `volume` or sets `error`.

bool ReadDemo(const VolumeRequest& request, Volume& volume, std::string& error)
{
  for (int d : request.DemoDimensions)
  {
    if (d < 2 || d > 2048)
    {
      error = "demo dimensions must be between 2 and 2048";
      return false;
    }
  }
  vtkNew<vtkSparseVolumeSource> source;
  if (request.DemoPhantom == "engine")
  {
    source->SetPhantomToEngine();
  }
  else if (request.DemoPhantom == "blobs")
  {
    source->SetPhantomToBlobs();
  }
  else
  {
    error = "unknown phantom '" + request.DemoPhantom + "' (engine or blobs)";
    return false;
  }
  source->SetDimensions(const_cast<int*>(request.DemoDimensions));
  source->Update();
  volume.Image = source->GetOutput();
  std::ostringstream name;
  name << "generated " << request.DemoPhantom << " " << request.DemoDimensions[0] << "x"
       << request.DemoDimensions[1] << "x" << request.DemoDimensions[2];
  volume.Name = name.str();
  return true;
}

bool ReadRaw(const VolumeRequest& request, Volume& volume, std::string& error)
{
  if (request.RawLayout.empty())
  {
    error = "a raw file needs its layout: --raw DIMSxTYPE (e.g. 256x256x128xuint8)";
    return false;
  }
  RawLayout layout;
  if (!VolumeReader::ParseRawLayout(request.RawLayout, layout, error))
  {
    return false;
  }
  if (request.RawHeaderBytes < 0)
  {
    error = "--header-bytes must not be negative";
    return false;
  }
  const unsigned long long voxels = 1ull * layout.Dimensions[0] * layout.Dimensions[1] *
    layout.Dimensions[2];
  const unsigned long long expected = voxels * layout.ValueSize + request.RawHeaderBytes;
  std::error_code ec;
  const unsigned long long actual = fs::file_size(request.Path, ec);
  if (ec)
  {
    error = "cannot determine the file size: " + ec.message();
    return false;
  }
  if (actual != expected)
  {
    std::ostringstream o;
    o << "wrong raw size: the file has " << actual << " bytes, but " << request.RawLayout
      << " needs " << expected << " bytes (" << voxels << " voxels of " << layout.ValueSize
      << " bytes";
    if (request.RawHeaderBytes)
    {
      o << " after a header of " << request.RawHeaderBytes << " bytes";
    }
    o << ")";
    error = o.str();
    return false;
  }
  ScopedVTKOutputCapture capture;
  vtkNew<vtkImageReader2> reader;
  reader->SetFileName(request.Path.c_str());
  reader->SetFileDimensionality(3);
  reader->SetDataScalarType(layout.ScalarType);
  reader->SetNumberOfScalarComponents(1);
  reader->SetDataExtent(0, layout.Dimensions[0] - 1, 0, layout.Dimensions[1] - 1, 0,
    layout.Dimensions[2] - 1);
  reader->SetHeaderSize(static_cast<unsigned long>(request.RawHeaderBytes));
  reader->SetFileLowerLeft(1); // x fastest, then y, then z, as stored: no flip
  if (request.RawBigEndian)
  {
    reader->SetDataByteOrderToBigEndian();
  }
  else
  {
    reader->SetDataByteOrderToLittleEndian();
  }
  if (!Update(reader, capture, error))
  {
    return false;
  }
  volume.Image = reader->GetOutput();
  return true;
}

bool ReadNIFTI(const std::string& path, Volume& volume, std::string& error)
{
  ScopedVTKOutputCapture capture;
  vtkNew<vtkNIFTIImageReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    error = "not a NIfTI file (corrupt header?)";
    return false;
  }
  reader->SetFileName(path.c_str());
  if (!Update(reader, capture, error))
  {
    return false;
  }
  volume.Image = reader->GetOutput();
  // The reader leaves the origin at 0 and gives the placement as a matrix:
  // the sform if the file has one, else the qform.
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  vtkMatrix4x4* placement = nullptr;
  if (header && header->GetSFormCode() > 0 && reader->GetSFormMatrix())
  {
    placement = reader->GetSFormMatrix();
  }
  else if (reader->GetQFormMatrix())
  {
    placement = reader->GetQFormMatrix();
  }
  if (placement)
  {
    if (IsTranslationOnly(placement))
    {
      volume.Image->SetOrigin(
        placement->GetElement(0, 3), placement->GetElement(1, 3), placement->GetElement(2, 3));
    }
    else
    {
      volume.Pose = vtkSmartPointer<vtkMatrix4x4>::New();
      volume.Pose->DeepCopy(placement);
    }
  }
  return true;
}

template <class Reader>
bool ReadWith(const std::string& path, Volume& volume, std::string& error)
{
  ScopedVTKOutputCapture capture;
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  if (!Update(reader, capture, error))
  {
    return false;
  }
  volume.Image = reader->GetOutput();
  return true;
}

bool ReadMeta(const std::string& path, Volume& volume, std::string& error)
{
  vtkNew<vtkMetaImageReader> probe;
  if (!probe->CanReadFile(path.c_str()))
  {
    error = "not a MetaImage file (corrupt header?)";
    return false;
  }
  return ReadWith<vtkMetaImageReader>(path, volume, error);
}

bool ReadNrrd(const std::string& path, Volume& volume, std::string& error)
{
  vtkNew<vtkNrrdReader> probe;
  if (!probe->CanReadFile(path.c_str()))
  {
    error = "not a NRRD file (corrupt header?)";
    return false;
  }
  return ReadWith<vtkNrrdReader>(path, volume, error);
}

bool ReadDICOM(const std::string& folder, Volume& volume, std::string& error)
{
  ScopedVTKOutputCapture capture;
  vtkNew<vtkDICOMImageReader> reader;
  reader->SetDirectoryName(folder.c_str());
  if (!Update(reader, capture, error))
  {
    return false;
  }
  volume.Image = reader->GetOutput();
  return true;
}

bool ReadSlices(const std::string& path, Volume& volume, std::string& error)
{
  volume.Image = vtkSmartPointer<vtkImageData>::New();
  std::error_code ec;
  return fs::is_directory(path, ec) ? SliceStackReader::ReadFolder(path, volume.Image, error)
                                    : SliceStackReader::ReadFile(path, volume.Image, error);
}

/// The checks every volume must pass before it reaches the mapper.
bool Validate(Volume& volume, std::string& error)
{
  vtkImageData* image = volume.Image;
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!image || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    error = "the file holds no image data";
    return false;
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    std::ostringstream o;
    o << "a volume needs at least 2 points along each axis, this one has " << dims[0] << "x"
      << dims[1] << "x" << dims[2];
    error = o.str();
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    error = "the image has no point scalars";
    return false;
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error = "the image's scalars do not match its dimensions (truncated data?)";
    return false;
  }
  if (!VolumeReader::TypeName(scalars->GetDataType()))
  {
    error = std::string("voxels of type ") + scalars->GetDataTypeAsString() + " are not supported";
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    std::cerr << "brickvertex-viewer: warning: the volume has " << scalars->GetNumberOfComponents()
              << " components per voxel; showing the first\n";
    vtkNew<vtkImageExtractComponents> first;
    first->SetInputData(image);
    first->SetComponents(0);
    first->Update();
    volume.Image = first->GetOutput();
  }
  return true;
}

} // namespace

//------------------------------------------------------------------------------
const char* VolumeReader::Formats()
{
  return "vti mha nrrd nii dicom raw slices";
}

//------------------------------------------------------------------------------
const char* VolumeReader::TypeName(int type)
{
  for (const TypeEntry& t : Types())
  {
    if (t.Type == type)
    {
      return t.Name;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
bool VolumeReader::ParseRawLayout(const std::string& text, RawLayout& layout, std::string& error)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(Lower(text));
  while (std::getline(in, part, 'x'))
  {
    parts.push_back(part);
  }
  if (parts.size() != 4)
  {
    error = "bad raw layout '" + text + "': expected DIMSxTYPE, e.g. 256x256x128xuint8";
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    char* end = nullptr;
    const long d = std::strtol(parts[i].c_str(), &end, 10);
    if (parts[i].empty() || *end || d < 1 || d > 65536)
    {
      error = "bad raw dimension '" + parts[i] + "' in '" + text + "'";
      return false;
    }
    layout.Dimensions[i] = static_cast<int>(d);
  }
  for (const TypeEntry& t : Types())
  {
    if (parts[3] == t.Name)
    {
      layout.ScalarType = t.Type;
      layout.ValueSize = t.Size;
      return true;
    }
  }
  error = "unknown raw voxel type '" + parts[3] +
    "' (uint8 int8 uint16 int16 uint32 int32 float32 float64)";
  return false;
}

//------------------------------------------------------------------------------
std::string VolumeReader::DetectFormat(const std::string& path, std::string& error)
{
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    bool images = false;
    for (const auto& entry : fs::directory_iterator(path, ec))
    {
      if (!entry.is_regular_file(ec))
      {
        continue;
      }
      const std::string ext = Lower(entry.path().extension().string());
      if (ext == ".dcm" || ext == ".ima" || HasDICOMMagic(entry.path()))
      {
        return "dicom";
      }
      images = images || SliceStackReader::IsSliceImage(entry.path().string());
    }
    if (images)
    {
      return "slices";
    }
    error = "the folder holds neither DICOM files nor slice images";
    return std::string();
  }
  const std::string name = Lower(fs::path(path).filename().string());
  struct Suffix
  {
    const char* Text;
    const char* Format;
  };
  static const Suffix suffixes[] = { { ".vti", "vti" }, { ".mha", "mha" }, { ".mhd", "mha" },
    { ".nrrd", "nrrd" }, { ".nhdr", "nrrd" }, { ".nii", "nii" }, { ".nii.gz", "nii" },
    { ".raw", "raw" }, { ".bin", "raw" }, { ".tif", "slices" }, { ".tiff", "slices" },
    { ".dcm", "dicom" } };
  for (const Suffix& s : suffixes)
  {
    if (EndsWith(name, s.Text))
    {
      return s.Format;
    }
  }
  error = "unknown file type '" + fs::path(path).extension().string() + "' (use --format: " +
    Formats() + ")";
  return std::string();
}

//------------------------------------------------------------------------------
bool VolumeReader::Read(const VolumeRequest& request, Volume& volume, std::string& error)
{
  volume = Volume();
  std::string reason;
  if (request.Path.empty())
  {
    volume.Format = "demo";
    if (!ReadDemo(request, volume, reason))
    {
      error = "cannot generate the demo volume: " + reason;
      return false;
    }
  }
  else
  {
    const std::string& path = request.Path;
    if (!IsReadableFile(path, reason))
    {
      error = "cannot read '" + path + "': " + reason;
      return false;
    }
    std::string format = request.Format;
    if (format.empty())
    {
      format = request.RawLayout.empty() ? DetectFormat(path, reason) : "raw";
      if (format.empty())
      {
        error = "cannot read '" + path + "': " + reason;
        return false;
      }
    }
    volume.Format = format;
    volume.Name = fs::path(path).filename().string();
    bool ok = false;
    if (format == "vti")
    {
      ok = ReadWith<vtkXMLImageDataReader>(path, volume, reason);
    }
    else if (format == "mha")
    {
      ok = ReadMeta(path, volume, reason);
    }
    else if (format == "nrrd")
    {
      ok = ReadNrrd(path, volume, reason);
    }
    else if (format == "nii")
    {
      ok = ReadNIFTI(path, volume, reason);
    }
    else if (format == "dicom")
    {
      std::error_code ec;
      ok = ReadDICOM(fs::is_directory(path, ec) ? path : fs::path(path).parent_path().string(),
        volume, reason);
    }
    else if (format == "raw")
    {
      ok = ReadRaw(request, volume, reason);
    }
    else if (format == "slices")
    {
      ok = ReadSlices(path, volume, reason);
    }
    else
    {
      reason = "unknown format '" + format + "' (" + Formats() + ")";
    }
    if (!ok)
    {
      error = "cannot read '" + path + "' as " + format + ": " + reason;
      return false;
    }
  }
  if (!Validate(volume, reason))
  {
    error = "cannot use '" + (request.Path.empty() ? volume.Name : request.Path) + "': " + reason;
    return false;
  }
  if (request.HasSpacing)
  {
    for (double s : request.Spacing)
    {
      if (!(s > 0.0))
      {
        error = "--spacing must be positive";
        return false;
      }
    }
    volume.Image->SetSpacing(request.Spacing);
  }
  if (request.HasOrigin)
  {
    volume.Image->SetOrigin(request.Origin);
  }
  return true;
}

} // namespace bvviewer
