/**
 * @class   vtkBrickVertexVolumeRepresentation
 * @brief   ParaView's image volume representation, rendered with BrickVertex
 *          empty-space skipping
 *
 * vtkImageVolumeRepresentation (ParaView's "Volume" for image data) with its
 * volume mapper replaced by a vtkBrickVertexSmartVolumeMapper: a
 * vtkSmartVolumeMapper whose GPU mappers are vtkBrickVertexVolumeMapper
 * instances. ParaView 5.11 forwards render mode, vector mode and component,
 * global illumination reach and volumetric scattering only to a
 * vtkSmartVolumeMapper or a vtkMultiBlockVolumeMapper (by down-cast), so the
 * mapper installed here is a vtkSmartVolumeMapper and every forwarded setting
 * reaches it; the one 5.11 forwards to vtkMultiBlockVolumeMapper only (the
 * 2D transfer function's Y-axis array) is forwarded here.
 *
 * Like ParaView's own Volume (whose vtkMultiBlockVolumeMapper turns it on),
 * rays are jittered, so the images equal those of "Volume".
 *
 * In parallel each rank renders (and bricks) its own piece; ParaView's
 * ordered compositing assembles the image. The statistics getters report this
 * process's piece; vtkSMBrickVertexRepresentationProxy gathers them over all
 * ranks (vtkPVBrickVertexInformation).
 *
 * @sa vtkBrickVertexSmartVolumeMapper vtkImageVolumeRepresentation
 */
#ifndef vtkBrickVertexVolumeRepresentation_h
#define vtkBrickVertexVolumeRepresentation_h

#include "vtkBrickVertexRepresentationsModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"

class vtkBrickVertexSmartVolumeMapper;

class VTKBRICKVERTEXREPRESENTATIONS_EXPORT vtkBrickVertexVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkBrickVertexVolumeRepresentation* New();
  vtkTypeMacro(vtkBrickVertexVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Brick edge in cells, 0 for automatic (default). GetBrickSize() returns
   * the value set, GetBrickSizeInUse() the edge the mapper uses.
   */
  void SetBrickSize(int size);
  int GetBrickSize();
  int GetBrickSizeInUse();
  ///@}

  ///@{
  /**
   * Empty-space skipping on (default) or off (then the image is rendered
   * exactly as ParaView's Volume renders it).
   */
  void SetEmptySpaceSkipping(bool skipping);
  bool GetEmptySpaceSkipping();
  ///@}

  ///@{
  /**
   * This process's statistics of the last frame (see
   * vtkBrickVertexSmartVolumeMapper): 0 bricks and visible bricks where this
   * process holds no piece (e.g. the client in client-server mode).
   */
  int GetNumberOfBricks();
  int GetNumberOfVisibleBricks();
  double GetLastCullTime();
  int GetCullCount();
  int GetSkippingActive();
  const char* GetFallbackReason();
  ///@}

  /**
   * 1 if this process holds a piece of the volume, else 0.
   */
  int GetNumberOfPieces();

  /**
   * The volume mapper (also reachable as GetActor()->GetMapper()).
   */
  vtkBrickVertexSmartVolumeMapper* GetBrickVertexMapper();

protected:
  vtkBrickVertexVolumeRepresentation();
  ~vtkBrickVertexVolumeRepresentation() override;

  /**
   * As the superclass, plus what 5.11 forwards to vtkMultiBlockVolumeMapper
   * only (the 2D transfer function's Y-axis array).
   */
  void UpdateMapperParameters() override;

private:
  vtkBrickVertexVolumeRepresentation(const vtkBrickVertexVolumeRepresentation&) = delete;
  void operator=(const vtkBrickVertexVolumeRepresentation&) = delete;
};

#endif
