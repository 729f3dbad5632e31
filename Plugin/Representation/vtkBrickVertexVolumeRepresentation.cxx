#include "vtkBrickVertexVolumeRepresentation.h"

#include "vtkBrickVertexSmartVolumeMapper.h"
#include "vtkDataObjectTree.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockVolumeMapper.h"
#include "vtkObjectFactory.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkBrickVertexVolumeRepresentation);

//------------------------------------------------------------------------------
vtkBrickVertexVolumeRepresentation::vtkBrickVertexVolumeRepresentation()
{
  // ParaView 5.11 holds the mapper in a vtkSmartPointer<vtkVolumeMapper> set
  // to a vtkMultiBlockVolumeMapper: keep that one for composite inputs and
  // install the BrickVertex front.
  this->CompositeMapper = this->VolumeMapper;
  this->BrickVertexMapper.TakeReference(vtkBrickVertexSmartVolumeMapper::New());
  // vtkMultiBlockVolumeMapper turns jittering on for the smart mappers it
  // creates; do the same so that the image is that of ParaView's Volume.
  this->BrickVertexMapper->UseJitteringOn();
  this->VolumeMapper = this->BrickVertexMapper;
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeRepresentation::~vtkBrickVertexVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkBrickVertexSmartVolumeMapper* vtkBrickVertexVolumeRepresentation::GetBrickVertexMapper()
{
  return this->BrickVertexMapper;
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeRepresentation::GetUsingCompositeMapper()
{
  return this->VolumeMapper == this->CompositeMapper;
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::UseMapper(vtkVolumeMapper* mapper)
{
  if (this->VolumeMapper == mapper)
  {
    return;
  }
  this->VolumeMapper = mapper;
  // What the superclass forwards when its properties are set (the rest it
  // forwards at every render, in UpdateMapperParameters()).
  this->Superclass::SetRequestedRenderMode(this->RequestedRenderMode);
  this->Superclass::SetBlendMode(this->BlendMode);
  this->Superclass::SetCropping(this->Cropping);
  this->Superclass::SetGlobalIlluminationReach(this->GlobalIlluminationReach);
  this->Superclass::SetVolumetricScatteringBlending(this->VolumetricScatteringBlending);
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
    this->UseMapper(vtkDataObjectTree::SafeDownCast(input)
        ? this->CompositeMapper.GetPointer()
        : static_cast<vtkVolumeMapper*>(this->BrickVertexMapper.GetPointer()));
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetRequestedRenderMode(int mode)
{
  this->RequestedRenderMode = mode;
  this->Superclass::SetRequestedRenderMode(mode);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetBlendMode(int mode)
{
  this->BlendMode = mode;
  this->Superclass::SetBlendMode(mode);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetCropping(int cropping)
{
  this->Cropping = cropping;
  this->Superclass::SetCropping(cropping);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetGlobalIlluminationReach(float reach)
{
  this->GlobalIlluminationReach = reach;
  this->Superclass::SetGlobalIlluminationReach(reach);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetVolumetricScatteringBlending(float blending)
{
  this->VolumetricScatteringBlending = blending;
  this->Superclass::SetVolumetricScatteringBlending(blending);
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetBrickSize(int size)
{
  if (size != this->GetBrickSize())
  {
    this->GetBrickVertexMapper()->SetBrickSize(size);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetBrickSize()
{
  return this->GetBrickVertexMapper()->GetRequestedBrickSize();
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetBrickSizeInUse()
{
  return this->GetBrickVertexMapper()->GetBrickSize();
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetEmptySpaceSkipping(bool skipping)
{
  if (skipping != this->GetEmptySpaceSkipping())
  {
    this->GetBrickVertexMapper()->SetEmptySpaceSkipping(skipping);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkBrickVertexVolumeRepresentation::GetEmptySpaceSkipping()
{
  return this->GetBrickVertexMapper()->GetEmptySpaceSkipping();
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::SetSkippingTolerance(double tolerance)
{
  if (tolerance != this->GetSkippingTolerance())
  {
    this->GetBrickVertexMapper()->SetSkippingTolerance(tolerance);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeRepresentation::GetSkippingTolerance()
{
  return this->GetBrickVertexMapper()->GetSkippingTolerance();
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeRepresentation::GetLastSkippingError()
{
  return this->GetUsingCompositeMapper() ? 0.0 : this->GetBrickVertexMapper()->GetLastSkippingError();
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetNumberOfPieces()
{
  return this->VolumeMapper->GetNumberOfInputConnections(0) > 0 &&
      this->VolumeMapper->GetDataObjectInput() != nullptr
    ? 1
    : 0;
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetNumberOfBricks()
{
  return this->GetNumberOfPieces() && !this->GetUsingCompositeMapper()
    ? this->GetBrickVertexMapper()->GetNumberOfBricks()
    : 0;
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetNumberOfVisibleBricks()
{
  return this->GetNumberOfPieces() && !this->GetUsingCompositeMapper()
    ? std::max(this->GetBrickVertexMapper()->GetNumberOfVisibleBricks(), 0)
    : 0;
}

//------------------------------------------------------------------------------
double vtkBrickVertexVolumeRepresentation::GetLastCullTime()
{
  return this->GetBrickVertexMapper()->GetLastCullTime();
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetCullCount()
{
  return this->GetBrickVertexMapper()->GetCullCount();
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexVolumeRepresentation::GetGPUMemorySize()
{
  return this->GetBrickVertexMapper()->GetGPUMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexVolumeRepresentation::GetBrickGPUMemorySize()
{
  return this->GetBrickVertexMapper()->GetBrickGPUMemorySize();
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetSkippingActive()
{
  return !this->GetUsingCompositeMapper() && this->GetBrickVertexMapper()->GetSkippingActive() ? 1
                                                                                               : 0;
}

//------------------------------------------------------------------------------
const char* vtkBrickVertexVolumeRepresentation::GetFallbackReason()
{
  if (!this->GetNumberOfPieces())
  {
    return "no piece of the volume on this process";
  }
  if (this->GetUsingCompositeMapper())
  {
    return "composite input: rendered by ParaView's vtkMultiBlockVolumeMapper, without skipping";
  }
  return this->GetBrickVertexMapper()->GetFallbackReason();
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();

  // ParaView 5.11 sets the 2D transfer function's Y-axis array on a
  // vtkMultiBlockVolumeMapper only; vtkSmartVolumeMapper has the same setter.
  if (!this->GetUsingCompositeMapper() && this->UseTransfer2D && this->Property &&
    this->Property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    const bool useArray = !this->UseGradientForTransfer2D && !this->ColorArray2Name.empty();
    this->GetBrickVertexMapper()->SetTransfer2DYAxisArray(
      useArray ? this->ColorArray2Name.c_str() : nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UsingCompositeMapper: " << (this->GetUsingCompositeMapper() ? "yes" : "no")
     << "\n";
  os << indent << "BrickVertexMapper:\n";
  this->GetBrickVertexMapper()->PrintSelf(os, indent.GetNextIndent());
}
