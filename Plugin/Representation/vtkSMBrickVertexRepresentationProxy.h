/**
 * @class   vtkSMBrickVertexRepresentationProxy
 * @brief   server-manager proxy of the "Brick Vertex Volume" representation
 *
 * A vtkSMRepresentationProxy (the XML tag BrickVertexRepresentationProxy
 * selects it) whose BrickVertex information properties (NumberOfBricks,
 * NumberOfVisibleBricks, LastCullTime, CullCount, BrickSizeInUse,
 * SkippingActive, NumberOfPieces, FallbackReason) hold the statistics of the
 * whole volume: UpdatePropertyInformation() gathers them from every
 * rendering process with vtkPVBrickVertexInformation. A plain information
 * property would read the representation object of one process only -- in
 * client-server mode the client's, which holds no piece of the volume.
 *
 * @sa vtkPVBrickVertexInformation vtkBrickVertexVolumeRepresentation
 */
#ifndef vtkSMBrickVertexRepresentationProxy_h
#define vtkSMBrickVertexRepresentationProxy_h

#include "vtkBrickVertexRepresentationsModule.h" // For export macro
#include "vtkSMRepresentationProxy.h"

class vtkPVBrickVertexInformation;

class VTKBRICKVERTEXREPRESENTATIONS_EXPORT vtkSMBrickVertexRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMBrickVertexRepresentationProxy* New();
  vtkTypeMacro(vtkSMBrickVertexRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Gather the statistics of the last frame from every rendering process
   * (the render servers, or the data servers where they are the same) into
   * `information`. Returns false if the proxy has no server-side objects.
   */
  bool GatherBrickVertexInformation(vtkPVBrickVertexInformation* information);

protected:
  vtkSMBrickVertexRepresentationProxy();
  ~vtkSMBrickVertexRepresentationProxy() override;

  /**
   * As the superclass, then replace the BrickVertex statistics with the
   * gathered ones.
   */
  void UpdatePropertyInformationInternal(vtkSMProperty* prop = nullptr) override;

private:
  vtkSMBrickVertexRepresentationProxy(const vtkSMBrickVertexRepresentationProxy&) = delete;
  void operator=(const vtkSMBrickVertexRepresentationProxy&) = delete;
};

#endif
