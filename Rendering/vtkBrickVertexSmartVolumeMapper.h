/**
 * @class   vtkBrickVertexSmartVolumeMapper
 * @brief   vtkSmartVolumeMapper whose GPU mappers skip empty bricks
 *
 * A vtkSmartVolumeMapper (same API, same choices between the GPU ray caster,
 * the CPU ray caster and OSPRay, same vector modes, 2D transfer functions and
 * low-resolution interactive mapper) whose two GPU mappers, the full
 * resolution one and the low-resolution one used for interactive frames, are
 * vtkBrickVertexVolumeMapper instances instead of the
 * vtkOpenGLGPUVolumeRayCastMapper that vtkSmartVolumeMapper creates. Images
 * are those of vtkSmartVolumeMapper: the BrickVertex mapper renders exactly
 * like VTK's ray caster, skipping only empty space.
 *
 * Everything vtkSmartVolumeMapper forwards to its GPU mapper (cropping, blend
 * mode, jittering, sample distance, 2D transfer-function array, global
 * illumination reach, volumetric scattering, vector-mode input and weights,
 * interactive AutoAdjustSampleDistances) reaches the BrickVertex mappers
 * unchanged; so does vtkSmartVolumeMapper's locking of the GPU mapper's sample
 * distance to the input spacing (the BrickVertex mapper keeps every sample on
 * whatever lattice VTK uses). BrickSize and EmptySpaceSkipping are set on both
 * GPU mappers; the counters report the mapper that rendered last.
 *
 * Useful on its own to any VTK application that uses vtkSmartVolumeMapper,
 * and the mapper of ParaView's "Brick Vertex Volume" representation.
 *
 * @sa vtkBrickVertexVolumeMapper vtkSmartVolumeMapper
 */
#ifndef vtkBrickVertexSmartVolumeMapper_h
#define vtkBrickVertexSmartVolumeMapper_h

#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartVolumeMapper.h"

#include <string> // For the fallback reason

class vtkBrickVertexVolumeMapper;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickVertexSmartVolumeMapper : public vtkSmartVolumeMapper
{
public:
  static vtkBrickVertexSmartVolumeMapper* New();
  vtkTypeMacro(vtkBrickVertexSmartVolumeMapper, vtkSmartVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Brick edge in cells for both GPU mappers, 0 for automatic (the default);
   * see vtkBrickVertexVolumeMapper::SetBrickSize(). GetBrickSize() returns
   * the edge in use, GetRequestedBrickSize() the value set (0 = automatic).
   */
  void SetBrickSize(int size);
  int GetBrickSize();
  int GetRequestedBrickSize();
  ///@}

  ///@{
  /**
   * Use empty-space skipping in both GPU mappers (default on). Off renders
   * exactly like vtkSmartVolumeMapper.
   */
  void SetEmptySpaceSkipping(bool skipping);
  bool GetEmptySpaceSkipping();
  void EmptySpaceSkippingOn() { this->SetEmptySpaceSkipping(true); }
  void EmptySpaceSkippingOff() { this->SetEmptySpaceSkipping(false); }
  ///@}

  ///@{
  /**
   * The skipping tolerance of both GPU mappers (default 0, exact); see
   * vtkBrickVertexVolumeMapper::SetSkippingTolerance(). Clamped to [0, 1].
   * GetLastSkippingError() is the bound that held for the last frame of
   * the mapper that rendered it (0 when exact or not rendered on the GPU).
   */
  void SetSkippingTolerance(double tolerance);
  double GetSkippingTolerance();
  double GetLastSkippingError();
  ///@}
  ///@{
  /**
   * The two BrickVertex mappers this mapper renders with on the GPU: the full
   * resolution one (vtkSmartVolumeMapper's GPUMapper) and the low-resolution
   * one used for interactive frames of volumes too large for the GPU
   * (LowResModeResample). GetLastUsedBrickVertexMapper() is the one that
   * rendered the last frame, nullptr if that frame did not use the GPU
   * (ray-cast or OSPRay render mode, unsupported hardware, no frame yet).
   */
  vtkBrickVertexVolumeMapper* GetBrickVertexMapper();
  vtkBrickVertexVolumeMapper* GetBrickVertexLowResMapper();
  vtkBrickVertexVolumeMapper* GetLastUsedBrickVertexMapper();
  ///@}

  ///@{
  /**
   * Counters of the mapper that rendered last (GetLastUsedBrickVertexMapper(),
   * else the full-resolution one): see vtkBrickVertexVolumeMapper. Before any
   * skipping frame GetNumberOfBricks() is 0 and GetNumberOfVisibleBricks()
   * -1.
   */
  int GetNumberOfBricks();
  int GetNumberOfVisibleBricks();
  int GetCullCount();
  int GetBrickBuildCount();
  double GetLastCullTime();
  ///@}

  ///@{
  /**
   * GPU memory of both BrickVertex mappers together (full and low
   * resolution: both may hold resources), see
   * vtkBrickVertexVolumeMapper::GetGPUMemorySize().
   */
  vtkIdType GetGPUMemorySize();
  vtkIdType GetBrickGPUMemorySize();
  ///@}

  ///@{
  /**
   * Whether the last frame used empty-space skipping, and if not, why (empty
   * when it did). Frames not rendered by a BrickVertex mapper (ray-cast or
   * OSPRay render mode) say so.
   */
  bool GetSkippingActive();
  const char* GetFallbackReason();
  ///@}

  /**
   * As vtkSmartVolumeMapper; records which mapper rendered.
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

protected:
  vtkBrickVertexSmartVolumeMapper();
  ~vtkBrickVertexSmartVolumeMapper() override;

  /**
   * The mapper whose counters are reported.
   */
  vtkBrickVertexVolumeMapper* GetReportingMapper();

  bool LastFrameOnGPU = false;
  bool LastFrameLowRes = false;
  std::string FallbackReason;

private:
  vtkBrickVertexSmartVolumeMapper(const vtkBrickVertexSmartVolumeMapper&) = delete;
  void operator=(const vtkBrickVertexSmartVolumeMapper&) = delete;
};

#endif
