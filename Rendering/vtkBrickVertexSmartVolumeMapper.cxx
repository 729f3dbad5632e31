#include "vtkBrickVertexSmartVolumeMapper.h"

#include "vtkBrickVertexVolumeMapper.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBrickVertexSmartVolumeMapper);

namespace
{
// vtkSmartVolumeMapper's constructor creates its GPU mappers with
// vtkGPUVolumeRayCastMapper::New() (VTK 9.2) and keeps them in raw pointers
// it deletes in its destructor. Replace one with a BrickVertex mapper holding
// the settings that constructor gave it.
vtkBrickVertexVolumeMapper* Replace(vtkGPUVolumeRayCastMapper*& slot)
{
  vtkBrickVertexVolumeMapper* mapper = vtkBrickVertexVolumeMapper::New();
  if (slot)
  {
    mapper->SetLockSampleDistanceToInputSpacing(slot->GetLockSampleDistanceToInputSpacing());
    mapper->SetComputeNormalFromOpacity(slot->GetComputeNormalFromOpacity());
    mapper->SetGlobalIlluminationReach(slot->GetGlobalIlluminationReach());
    mapper->SetVolumetricScatteringBlending(slot->GetVolumetricScatteringBlending());
    mapper->SetMaxMemoryInBytes(slot->GetMaxMemoryInBytes());
    mapper->SetMaxMemoryFraction(slot->GetMaxMemoryFraction());
    slot->Delete();
  }
  slot = mapper;
  return mapper;
}

vtkBrickVertexVolumeMapper* AsBrickVertex(vtkGPUVolumeRayCastMapper* mapper)
{
  return static_cast<vtkBrickVertexVolumeMapper*>(mapper);
}
} // namespace

//------------------------------------------------------------------------------
vtkBrickVertexSmartVolumeMapper::vtkBrickVertexSmartVolumeMapper()
{
  Replace(this->GPUMapper);
  Replace(this->GPULowResMapper);
  this->FallbackReason = "not rendered yet";
}

//------------------------------------------------------------------------------
vtkBrickVertexSmartVolumeMapper::~vtkBrickVertexSmartVolumeMapper() = default;

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper* vtkBrickVertexSmartVolumeMapper::GetBrickVertexMapper()
{
  return AsBrickVertex(this->GPUMapper);
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper* vtkBrickVertexSmartVolumeMapper::GetBrickVertexLowResMapper()
{
  return AsBrickVertex(this->GPULowResMapper);
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper* vtkBrickVertexSmartVolumeMapper::GetLastUsedBrickVertexMapper()
{
  if (!this->LastFrameOnGPU)
  {
    return nullptr;
  }
  return this->LastFrameLowRes ? this->GetBrickVertexLowResMapper() : this->GetBrickVertexMapper();
}

//------------------------------------------------------------------------------
vtkBrickVertexVolumeMapper* vtkBrickVertexSmartVolumeMapper::GetReportingMapper()
{
  vtkBrickVertexVolumeMapper* last = this->GetLastUsedBrickVertexMapper();
  return last ? last : this->GetBrickVertexMapper();
}

//------------------------------------------------------------------------------
void vtkBrickVertexSmartVolumeMapper::SetBrickSize(int size)
{
  const int before = this->GetRequestedBrickSize();
  this->GetBrickVertexMapper()->SetBrickSize(size);
  this->GetBrickVertexLowResMapper()->SetBrickSize(size);
  if (this->GetRequestedBrickSize() != before)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkBrickVertexSmartVolumeMapper::GetBrickSize()
{
  return this->GetBrickVertexMapper()->GetBrickSize();
}

//------------------------------------------------------------------------------
int vtkBrickVertexSmartVolumeMapper::GetRequestedBrickSize()
{
  vtkBrickVertexVolumeMapper* mapper = this->GetBrickVertexMapper();
  return mapper->GetAutomaticBrickSize() ? 0 : mapper->GetBrickSize();
}

//------------------------------------------------------------------------------
void vtkBrickVertexSmartVolumeMapper::SetEmptySpaceSkipping(bool skipping)
{
  if (skipping != this->GetEmptySpaceSkipping() ||
    skipping != this->GetBrickVertexLowResMapper()->GetEmptySpaceSkipping())
  {
    this->GetBrickVertexMapper()->SetEmptySpaceSkipping(skipping);
    this->GetBrickVertexLowResMapper()->SetEmptySpaceSkipping(skipping);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkBrickVertexSmartVolumeMapper::GetEmptySpaceSkipping()
{
  return this->GetBrickVertexMapper()->GetEmptySpaceSkipping();
}

//------------------------------------------------------------------------------
void vtkBrickVertexSmartVolumeMapper::SetSkippingTolerance(double tolerance)
{
  const double before = this->GetSkippingTolerance();
  this->GetBrickVertexMapper()->SetSkippingTolerance(tolerance);
  this->GetBrickVertexLowResMapper()->SetSkippingTolerance(tolerance);
  if (this->GetSkippingTolerance() != before)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkBrickVertexSmartVolumeMapper::GetSkippingTolerance()
{
  return this->GetBrickVertexMapper()->GetSkippingTolerance();
}

//------------------------------------------------------------------------------
double vtkBrickVertexSmartVolumeMapper::GetLastSkippingError()
{
  return this->LastFrameOnGPU ? this->GetReportingMapper()->GetLastSkippingError() : 0.0;
}

//------------------------------------------------------------------------------
int vtkBrickVertexSmartVolumeMapper::GetNumberOfBricks()
{
  return this->GetReportingMapper()->GetNumberOfBricks();
}

//------------------------------------------------------------------------------
int vtkBrickVertexSmartVolumeMapper::GetNumberOfVisibleBricks()
{
  return this->GetReportingMapper()->GetNumberOfVisibleBricks();
}

//------------------------------------------------------------------------------
int vtkBrickVertexSmartVolumeMapper::GetCullCount()
{
  return this->GetReportingMapper()->GetCullCount();
}

//------------------------------------------------------------------------------
int vtkBrickVertexSmartVolumeMapper::GetBrickBuildCount()
{
  return this->GetReportingMapper()->GetBrickBuildCount();
}

//------------------------------------------------------------------------------
double vtkBrickVertexSmartVolumeMapper::GetLastCullTime()
{
  return this->GetReportingMapper()->GetLastCullTime();
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexSmartVolumeMapper::GetGPUMemorySize()
{
  return this->GetBrickVertexMapper()->GetGPUMemorySize() +
    this->GetBrickVertexLowResMapper()->GetGPUMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkBrickVertexSmartVolumeMapper::GetBrickGPUMemorySize()
{
  return this->GetBrickVertexMapper()->GetBrickGPUMemorySize() +
    this->GetBrickVertexLowResMapper()->GetBrickGPUMemorySize();
}

//------------------------------------------------------------------------------
bool vtkBrickVertexSmartVolumeMapper::GetSkippingActive()
{
  vtkBrickVertexVolumeMapper* last = this->GetLastUsedBrickVertexMapper();
  return last && last->GetSkippingActive();
}

//------------------------------------------------------------------------------
const char* vtkBrickVertexSmartVolumeMapper::GetFallbackReason()
{
  vtkBrickVertexVolumeMapper* last = this->GetLastUsedBrickVertexMapper();
  return last ? last->GetFallbackReason() : this->FallbackReason.c_str();
}

//------------------------------------------------------------------------------
void vtkBrickVertexSmartVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->Superclass::Render(ren, vol);

  // What vtkSmartVolumeMapper::Render() just chose.
  this->LastFrameOnGPU = this->CurrentRenderMode == vtkSmartVolumeMapper::GPURenderMode;
  this->LastFrameLowRes = this->LastFrameOnGPU && this->LowResGPUNecessary;
  switch (this->CurrentRenderMode)
  {
    case vtkSmartVolumeMapper::GPURenderMode:
      this->FallbackReason.clear();
      break;
    case vtkSmartVolumeMapper::RayCastRenderMode:
      this->FallbackReason = "render mode is ray cast (CPU): vtkFixedPointVolumeRayCastMapper";
      break;
    case vtkSmartVolumeMapper::OSPRayRenderMode:
      this->FallbackReason = "render mode is OSPRay";
      break;
    default:
      this->FallbackReason = this->GPUSupported ? "no supported render mode for this input"
                                                : "GPU ray casting is not supported here";
      break;
  }
}

//------------------------------------------------------------------------------
void vtkBrickVertexSmartVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BrickSize: " << this->GetBrickSize()
     << (this->GetRequestedBrickSize() == 0 ? " (automatic)" : "") << "\n";
  os << indent << "EmptySpaceSkipping: " << (this->GetEmptySpaceSkipping() ? "On" : "Off")
     << "\n";
  os << indent << "SkippingTolerance: " << this->GetSkippingTolerance()
     << ", LastSkippingError: " << this->GetLastSkippingError() << "\n";
  os << indent << "LastFrame: "
     << (this->LastFrameOnGPU ? (this->LastFrameLowRes ? "GPU, low resolution" : "GPU")
                              : "not on the GPU")
     << "\n";
  os << indent << "SkippingActive: " << (this->GetSkippingActive() ? "yes" : "no") << "\n";
  const char* reason = this->GetFallbackReason();
  os << indent << "FallbackReason: " << (reason[0] ? reason : "(none)") << "\n";
  os << indent << "BrickVertexMapper:\n";
  this->GetBrickVertexMapper()->PrintSelf(os, indent.GetNextIndent());
}
