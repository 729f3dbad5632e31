#include "vtkBrickVertexVolumeRepresentation.h"

#include "vtkBrickVertexSmartVolumeMapper.h"
#include "vtkObjectFactory.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkBrickVertexVolumeRepresentation);

//------------------------------------------------------------------------------
vtkBrickVertexVolumeRepresentation::vtkBrickVertexVolumeRepresentation()
{
  // ParaView 5.11 holds the mapper in a vtkSmartPointer<vtkVolumeMapper> set
  // to a vtkMultiBlockVolumeMapper: replace it.
  this->VolumeMapper.TakeReference(vtkBrickVertexSmartVolumeMapper::New());
  // vtkMultiBlockVolumeMapper turns jittering on for the smart mappers it
  // creates; do the same so that the image is that of ParaView's Volume.
  this->GetBrickVertexMapper()->UseJitteringOn();
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeRepresentation::~vtkBrickVertexVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkBrickVertexSmartVolumeMapper* vtkBrickVertexVolumeRepresentation::GetBrickVertexMapper()
{
  return static_cast<vtkBrickVertexSmartVolumeMapper*>(this->VolumeMapper.GetPointer());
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
int vtkBrickVertexVolumeRepresentation::GetNumberOfPieces()
{
  return this->VolumeMapper->GetNumberOfInputConnections(0) > 0 &&
      this->VolumeMapper->GetDataSetInput() != nullptr
    ? 1
    : 0;
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetNumberOfBricks()
{
  return this->GetNumberOfPieces() ? this->GetBrickVertexMapper()->GetNumberOfBricks() : 0;
}

//------------------------------------------------------------------------------
int vtkBrickVertexVolumeRepresentation::GetNumberOfVisibleBricks()
{
  return this->GetNumberOfPieces()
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
int vtkBrickVertexVolumeRepresentation::GetSkippingActive()
{
  return this->GetBrickVertexMapper()->GetSkippingActive() ? 1 : 0;
}

//------------------------------------------------------------------------------
const char* vtkBrickVertexVolumeRepresentation::GetFallbackReason()
{
  return this->GetNumberOfPieces() ? this->GetBrickVertexMapper()->GetFallbackReason()
                                   : "no piece of the volume on this process";
}

//------------------------------------------------------------------------------
void vtkBrickVertexVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();

  // ParaView 5.11 sets the 2D transfer function's Y-axis array on a
  // vtkMultiBlockVolumeMapper only; vtkSmartVolumeMapper has the same setter.
  if (this->UseTransfer2D && this->Property &&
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
  os << indent << "BrickVertexMapper:\n";
  this->GetBrickVertexMapper()->PrintSelf(os, indent.GetNextIndent());
}
