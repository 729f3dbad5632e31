#include "vtkBrickVertexObjectFactory.h"

#include "vtkBrickVertexVolumeMapper.h"
#include "vtkObjectFactoryCollection.h"
#include "vtkVersion.h"

#include <cstdlib>
#include <cstring>

vtkStandardNewMacro(vtkBrickVertexObjectFactory);

namespace
{
const char* const OverriddenClass = "vtkGPUVolumeRayCastMapper";
// The override VTK::RenderingVolumeOpenGL2 registers for the same class.
const char* const CompetingOverride = "vtkOpenGLGPUVolumeRayCastMapper";

int NumberOfOverridingInstances = 0;

vtkObject* CreateBrickVertexVolumeMapper()
{
  ++NumberOfOverridingInstances;
  return vtkBrickVertexVolumeMapper::New();
}

// The registered instance (nullptr while the override is off). VTK's factory
// collection owns it.
vtkBrickVertexObjectFactory* Registered = nullptr;

// Opt-in through the environment, when the library is loaded.
struct EnableFromEnvironment
{
  EnableFromEnvironment()
  {
    const char* value = std::getenv(vtkBrickVertexObjectFactory::GetEnvironmentVariableName());
    if (value && (std::strcmp(value, "1") == 0 || std::strcmp(value, "ON") == 0 ||
                   std::strcmp(value, "on") == 0 || std::strcmp(value, "true") == 0))
    {
      vtkBrickVertexObjectFactory::EnableGPUMapperOverride();
    }
  }
};
const EnableFromEnvironment enableFromEnvironment;
} // namespace

//------------------------------------------------------------------------------
vtkBrickVertexObjectFactory::vtkBrickVertexObjectFactory()
{
  this->RegisterOverride(OverriddenClass, "vtkBrickVertexVolumeMapper",
    "BrickVertex empty-space skipping GPU ray caster", 1, CreateBrickVertexVolumeMapper);
}

//------------------------------------------------------------------------------
vtkBrickVertexObjectFactory::~vtkBrickVertexObjectFactory() = default;

//------------------------------------------------------------------------------
const char* vtkBrickVertexObjectFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

//------------------------------------------------------------------------------
const char* vtkBrickVertexObjectFactory::GetDescription()
{
  return "BrickVertex: vtkGPUVolumeRayCastMapper -> vtkBrickVertexVolumeMapper (opt-in)";
}

//------------------------------------------------------------------------------
const char* vtkBrickVertexObjectFactory::GetEnvironmentVariableName()
{
  return "BRICKVERTEX_GPU_MAPPER_OVERRIDE";
}

//------------------------------------------------------------------------------
int vtkBrickVertexObjectFactory::GetNumberOfOverridingInstances()
{
  return NumberOfOverridingInstances;
}

//------------------------------------------------------------------------------
void vtkBrickVertexObjectFactory::EnableGPUMapperOverride()
{
  if (!Registered)
  {
    Registered = vtkBrickVertexObjectFactory::New();
    vtkObjectFactory::RegisterFactory(Registered);
    Registered->Delete();
  }
  // VTK takes the first enabled override in registration order: switch off
  // the OpenGL2 one wherever it is registered (it usually is, and first).
  vtkObjectFactory::SetAllEnableFlags(0, OverriddenClass, CompetingOverride);
}

//------------------------------------------------------------------------------
void vtkBrickVertexObjectFactory::DisableGPUMapperOverride()
{
  if (Registered)
  {
    vtkObjectFactory::UnRegisterFactory(Registered);
    Registered = nullptr;
  }
  vtkObjectFactory::SetAllEnableFlags(1, OverriddenClass, CompetingOverride);
}

//------------------------------------------------------------------------------
bool vtkBrickVertexObjectFactory::IsGPUMapperOverrideEnabled()
{
  if (!Registered)
  {
    return false;
  }
  vtkObjectFactoryCollection* factories = vtkObjectFactory::GetRegisteredFactories();
  return factories && factories->IsItemPresent(Registered) != 0;
}

//------------------------------------------------------------------------------
void vtkBrickVertexObjectFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GPUMapperOverrideEnabled: "
     << (vtkBrickVertexObjectFactory::IsGPUMapperOverrideEnabled() ? "yes" : "no") << "\n";
  os << indent << "NumberOfOverridingInstances: " << NumberOfOverridingInstances << "\n";
}
