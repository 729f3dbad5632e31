#include "vtkSMBrickVertexRepresentationProxy.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVBrickVertexInformation.h"
#include "vtkPVSession.h"
#include "vtkSMPropertyHelper.h"

#include <cstring>

vtkStandardNewMacro(vtkSMBrickVertexRepresentationProxy);

namespace
{
const char* const StatisticNames[] = { "NumberOfBricks", "NumberOfVisibleBricks", "LastCullTime",
  "CullCount", "BrickSizeInUse", "SkippingActive", "NumberOfPieces", "FallbackReason",
  "GPUMemorySize", "BrickGPUMemorySize" };
}

//------------------------------------------------------------------------------
vtkSMBrickVertexRepresentationProxy::vtkSMBrickVertexRepresentationProxy() = default;

//------------------------------------------------------------------------------
vtkSMBrickVertexRepresentationProxy::~vtkSMBrickVertexRepresentationProxy() = default;

//------------------------------------------------------------------------------
bool vtkSMBrickVertexRepresentationProxy::GatherBrickVertexInformation(
  vtkPVBrickVertexInformation* information)
{
  if (!information || !this->ObjectsCreated || this->Location == 0)
  {
    return false;
  }
  // Where the volume is rendered: the render servers (re-routed to the data
  // servers when they are the same processes, and to this process in a
  // built-in session or pvbatch).
  this->GatherInformation(information, vtkPVSession::RENDER_SERVER);
  return true;
}

//------------------------------------------------------------------------------
void vtkSMBrickVertexRepresentationProxy::UpdatePropertyInformationInternal(vtkSMProperty* prop)
{
  this->Superclass::UpdatePropertyInformationInternal(prop);

  bool wanted = prop == nullptr;
  for (const char* name : StatisticNames)
  {
    wanted = wanted || prop == this->GetProperty(name);
  }
  vtkNew<vtkPVBrickVertexInformation> info;
  if (!wanted || !this->GatherBrickVertexInformation(info))
  {
    return;
  }
  vtkSMPropertyHelper(this, "NumberOfBricks").Set(info->GetNumberOfBricks());
  vtkSMPropertyHelper(this, "NumberOfVisibleBricks").Set(info->GetNumberOfVisibleBricks());
  vtkSMPropertyHelper(this, "LastCullTime").Set(info->GetLastCullTime());
  vtkSMPropertyHelper(this, "CullCount").Set(info->GetCullCount());
  vtkSMPropertyHelper(this, "BrickSizeInUse").Set(info->GetBrickSizeInUse());
  vtkSMPropertyHelper(this, "SkippingActive").Set(info->GetSkippingActive());
  vtkSMPropertyHelper(this, "NumberOfPieces").Set(info->GetNumberOfPieces());
  vtkSMPropertyHelper(this, "FallbackReason").Set(info->GetFallbackReason());
  vtkSMPropertyHelper(this, "GPUMemorySize").Set(info->GetGPUMemorySize());
  vtkSMPropertyHelper(this, "BrickGPUMemorySize").Set(info->GetBrickGPUMemorySize());
}

//------------------------------------------------------------------------------
void vtkSMBrickVertexRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
