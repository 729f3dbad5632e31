/**
 * @class   vtkBrickVertexObjectFactory
 * @brief   opt-in object-factory override: vtkGPUVolumeRayCastMapper::New()
 *          returns a vtkBrickVertexVolumeMapper
 *
 * For existing VTK applications that create their GPU volume mapper with
 * vtkGPUVolumeRayCastMapper::New(), directly or through vtkSmartVolumeMapper
 * (whose GPU mappers VTK 9.2 creates that way) or vtkMultiBlockVolumeMapper:
 * with the override enabled, they render with BrickVertex empty-space
 * skipping without a code change. The override is OFF unless enabled, by
 *
 *   - calling vtkBrickVertexObjectFactory::EnableGPUMapperOverride()
 *     (Python: brickvertex.vtkBrickVertexObjectFactory.EnableGPUMapperOverride()),
 *   - or setting the environment variable BRICKVERTEX_GPU_MAPPER_OVERRIDE=1
 *     before the module's library is loaded (for applications one cannot
 *     change, e.g. ParaView: then its own "Volume" representation renders
 *     with BrickVertex too, and stops being the reference the "Brick Vertex
 *     Volume" representation is compared with).
 *
 * Only mappers created after enabling are affected. Enabling registers this
 * factory and switches off the competing override of
 * vtkGPUVolumeRayCastMapper by vtkOpenGLGPUVolumeRayCastMapper (from
 * VTK::RenderingVolumeOpenGL2, the only implementation on this VTK; it
 * registers first and VTK 9.2 takes the first enabled override);
 * DisableGPUMapperOverride() restores it.
 *
 * @sa vtkBrickVertexVolumeMapper vtkObjectFactory
 */
#ifndef vtkBrickVertexObjectFactory_h
#define vtkBrickVertexObjectFactory_h

#include "vtkObjectFactory.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickVertexObjectFactory : public vtkObjectFactory
{
public:
  static vtkBrickVertexObjectFactory* New();
  vtkTypeMacro(vtkBrickVertexObjectFactory, vtkObjectFactory);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  ///@{
  /**
   * Switch the override of vtkGPUVolumeRayCastMapper on or off for the
   * whole process, and query it. Idempotent.
   */
  static void EnableGPUMapperOverride();
  static void DisableGPUMapperOverride();
  static bool IsGPUMapperOverrideEnabled();
  ///@}

  /**
   * "BRICKVERTEX_GPU_MAPPER_OVERRIDE": set to 1 to enable the override when
   * the library is loaded.
   */
  static const char* GetEnvironmentVariableName();

  /**
   * How many vtkBrickVertexVolumeMapper instances the override has created
   * in this process (e.g. two per vtkSmartVolumeMapper created while it is
   * enabled), to check that an application really picked it up.
   */
  static int GetNumberOfOverridingInstances();

protected:
  vtkBrickVertexObjectFactory();
  ~vtkBrickVertexObjectFactory() override;

private:
  vtkBrickVertexObjectFactory(const vtkBrickVertexObjectFactory&) = delete;
  void operator=(const vtkBrickVertexObjectFactory&) = delete;
};

#endif
