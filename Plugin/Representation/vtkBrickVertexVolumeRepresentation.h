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
 * Composite inputs (multiblock or partitioned image data), which 5.11 renders
 * only with a vtkMultiBlockVolumeMapper, are rendered with one, exactly as
 * "Volume" renders them and without skipping (GetFallbackReason() says so);
 * the mapper-level settings follow whichever mapper is in use.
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
   * The skipping tolerance (vtkBrickVertexVolumeMapper::SetSkippingTolerance,
   * default 0: exact) and the bound that held for the last frame.
   */
  void SetSkippingTolerance(double tolerance);
  double GetSkippingTolerance();
  double GetLastSkippingError();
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
  vtkIdType GetGPUMemorySize();
  vtkIdType GetBrickGPUMemorySize();
  ///@}

  /**
   * 1 if this process holds a piece of the volume, else 0.
   */
  int GetNumberOfPieces();

  /**
   * The BrickVertex volume mapper (the one in use, GetActor()->GetMapper(),
   * unless the input is composite).
   */
  vtkBrickVertexSmartVolumeMapper* GetBrickVertexMapper();

  /**
   * Whether the input is composite and rendered by ParaView's own
   * vtkMultiBlockVolumeMapper.
   */
  bool GetUsingCompositeMapper();

  ///@{
  /**
   * As the superclass (forwarded to the mapper in use), remembered so that
   * both mappers get them.
   */
  void SetRequestedRenderMode(int mode);
  void SetBlendMode(int mode);
  void SetCropping(int cropping);
  void SetGlobalIlluminationReach(float reach);
  void SetVolumetricScatteringBlending(float blending);
  ///@}

protected:
  vtkBrickVertexVolumeRepresentation();
  ~vtkBrickVertexVolumeRepresentation() override;

  /**
   * As the superclass, plus what 5.11 forwards to vtkMultiBlockVolumeMapper
   * only (the 2D transfer function's Y-axis array).
   */
  void UpdateMapperParameters() override;

  /**
   * Chooses the mapper for the input (BrickVertex for image data, ParaView's
   * multiblock mapper for composite data), then as the superclass.
   */
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Makes `mapper` the one in use, with the remembered settings.
   */
  void UseMapper(vtkVolumeMapper* mapper);

  vtkSmartPointer<vtkBrickVertexSmartVolumeMapper> BrickVertexMapper;
  vtkSmartPointer<vtkVolumeMapper> CompositeMapper;
  int RequestedRenderMode = 0;
  int BlendMode = 0;
  int Cropping = 0;
  float GlobalIlluminationReach = 0.0f;
  float VolumetricScatteringBlending = 0.0f;

private:
  vtkBrickVertexVolumeRepresentation(const vtkBrickVertexVolumeRepresentation&) = delete;
  void operator=(const vtkBrickVertexVolumeRepresentation&) = delete;
};

#endif
