#include "vtkPVBrickVertexInformation.h"

#include "vtkBrickVertexVolumeRepresentation.h"
#include "vtkClientServerStream.h"
#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkPVBrickVertexInformation);

//------------------------------------------------------------------------------
vtkPVBrickVertexInformation::vtkPVBrickVertexInformation()
{
  this->RootOnly = 0; // gather from every rank
}

//------------------------------------------------------------------------------
vtkPVBrickVertexInformation::~vtkPVBrickVertexInformation() = default;

//------------------------------------------------------------------------------
void vtkPVBrickVertexInformation::CopyFromObject(vtkObject* object)
{
  auto* representation = vtkBrickVertexVolumeRepresentation::SafeDownCast(object);
  if (!representation || representation->GetNumberOfPieces() == 0)
  {
    return; // nothing rendered here (e.g. a client in client-server mode)
  }
  this->NumberOfPieces = 1;
  this->NumberOfSkippingPieces = representation->GetSkippingActive();
  this->NumberOfBricks = representation->GetNumberOfBricks();
  this->NumberOfVisibleBricks = representation->GetNumberOfVisibleBricks();
  this->CullCount = representation->GetCullCount();
  this->BrickSizeInUse = representation->GetBrickSizeInUse();
  this->LastCullTime = representation->GetLastCullTime();
  this->FallbackReason = representation->GetFallbackReason();
  this->GPUMemorySize = representation->GetGPUMemorySize();
  this->BrickGPUMemorySize = representation->GetBrickGPUMemorySize();
}

//------------------------------------------------------------------------------
void vtkPVBrickVertexInformation::AddInformation(vtkPVInformation* other)
{
  auto* info = vtkPVBrickVertexInformation::SafeDownCast(other);
  if (!info || info->NumberOfPieces == 0)
  {
    return;
  }
  if (this->NumberOfPieces == 0)
  {
    this->BrickSizeInUse = info->BrickSizeInUse;
  }
  this->NumberOfPieces += info->NumberOfPieces;
  this->NumberOfSkippingPieces += info->NumberOfSkippingPieces;
  this->NumberOfBricks += info->NumberOfBricks;
  this->NumberOfVisibleBricks += info->NumberOfVisibleBricks;
  this->CullCount = std::max(this->CullCount, info->CullCount);
  this->BrickSizeInUse = std::max(this->BrickSizeInUse, info->BrickSizeInUse);
  this->LastCullTime = std::max(this->LastCullTime, info->LastCullTime);
  this->GPUMemorySize += info->GPUMemorySize;
  this->BrickGPUMemorySize += info->BrickGPUMemorySize;
  if (this->FallbackReason.empty())
  {
    this->FallbackReason = info->FallbackReason;
  }
}

//------------------------------------------------------------------------------
void vtkPVBrickVertexInformation::CopyToStream(vtkClientServerStream* stream)
{
  stream->Reset();
  *stream << vtkClientServerStream::Reply << this->NumberOfPieces << this->NumberOfSkippingPieces
          << this->NumberOfBricks << this->NumberOfVisibleBricks << this->CullCount
          << this->BrickSizeInUse << this->LastCullTime << this->FallbackReason.c_str()
          << static_cast<vtkTypeInt64>(this->GPUMemorySize)
          << static_cast<vtkTypeInt64>(this->BrickGPUMemorySize) << vtkClientServerStream::End;
}

//------------------------------------------------------------------------------
void vtkPVBrickVertexInformation::CopyFromStream(const vtkClientServerStream* stream)
{
  int index = 0;
  stream->GetArgument(0, index++, &this->NumberOfPieces);
  stream->GetArgument(0, index++, &this->NumberOfSkippingPieces);
  stream->GetArgument(0, index++, &this->NumberOfBricks);
  stream->GetArgument(0, index++, &this->NumberOfVisibleBricks);
  stream->GetArgument(0, index++, &this->CullCount);
  stream->GetArgument(0, index++, &this->BrickSizeInUse);
  stream->GetArgument(0, index++, &this->LastCullTime);
  const char* reason = nullptr;
  stream->GetArgument(0, index++, &reason);
  this->FallbackReason = reason ? reason : "";
  vtkTypeInt64 bytes = 0;
  stream->GetArgument(0, index++, &bytes);
  this->GPUMemorySize = static_cast<vtkIdType>(bytes);
  stream->GetArgument(0, index++, &bytes);
  this->BrickGPUMemorySize = static_cast<vtkIdType>(bytes);
}

//------------------------------------------------------------------------------
void vtkPVBrickVertexInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPieces: " << this->NumberOfPieces << "\n";
  os << indent << "NumberOfSkippingPieces: " << this->NumberOfSkippingPieces << "\n";
  os << indent << "NumberOfBricks: " << this->NumberOfBricks << "\n";
  os << indent << "NumberOfVisibleBricks: " << this->NumberOfVisibleBricks << "\n";
  os << indent << "CullCount: " << this->CullCount << "\n";
  os << indent << "BrickSizeInUse: " << this->BrickSizeInUse << "\n";
  os << indent << "LastCullTime: " << this->LastCullTime << " ms\n";
  os << indent << "FallbackReason: " << this->FallbackReason << "\n";
  os << indent << "GPUMemorySize: " << this->GPUMemorySize << " bytes\n";
  os << indent << "BrickGPUMemorySize: " << this->BrickGPUMemorySize << " bytes\n";
}
