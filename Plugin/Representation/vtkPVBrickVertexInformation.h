/**
 * @class   vtkPVBrickVertexInformation
 * @brief   BrickVertex statistics of a representation, gathered over ranks
 *
 * Gathered from every process holding a vtkBrickVertexVolumeRepresentation
 * (vtkSMProxy::GatherInformation): the bricks and visible bricks of all pieces
 * summed, the longest last cull time and the most culls any piece ran, the
 * number of pieces and how many of them skipped in their last frame, the
 * brick size in use, the first reason a piece gave for not skipping, and the
 * GPU memory of the BrickVertex mappers (all of it, and its brick part)
 * summed.
 *
 * @sa vtkSMBrickVertexRepresentationProxy vtkBrickVertexVolumeRepresentation
 */
#ifndef vtkPVBrickVertexInformation_h
#define vtkPVBrickVertexInformation_h

#include "vtkBrickVertexRepresentationsModule.h" // For export macro
#include "vtkPVInformation.h"

#include <string> // For the reason

class VTKBRICKVERTEXREPRESENTATIONS_EXPORT vtkPVBrickVertexInformation : public vtkPVInformation
{
public:
  static vtkPVBrickVertexInformation* New();
  vtkTypeMacro(vtkPVBrickVertexInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void CopyFromObject(vtkObject* object) override;
  void AddInformation(vtkPVInformation* other) override;
  void CopyToStream(vtkClientServerStream* stream) override;
  void CopyFromStream(const vtkClientServerStream* stream) override;

  vtkGetMacro(NumberOfPieces, int);
  vtkGetMacro(NumberOfSkippingPieces, int);
  vtkGetMacro(NumberOfBricks, int);
  vtkGetMacro(NumberOfVisibleBricks, int);
  vtkGetMacro(CullCount, int);
  vtkGetMacro(BrickSizeInUse, int);
  vtkGetMacro(LastCullTime, double);
  vtkGetMacro(GPUMemorySize, vtkIdType);
  vtkGetMacro(BrickGPUMemorySize, vtkIdType);
  const char* GetFallbackReason() const { return this->FallbackReason.c_str(); }

  /**
   * 1 when at least one piece rendered and every piece skipped.
   */
  int GetSkippingActive() const
  {
    return this->NumberOfPieces > 0 && this->NumberOfSkippingPieces == this->NumberOfPieces;
  }

protected:
  vtkPVBrickVertexInformation();
  ~vtkPVBrickVertexInformation() override;

  int NumberOfPieces = 0;
  int NumberOfSkippingPieces = 0;
  int NumberOfBricks = 0;
  int NumberOfVisibleBricks = 0;
  int CullCount = 0;
  int BrickSizeInUse = 0;
  double LastCullTime = 0.0;
  vtkIdType GPUMemorySize = 0;
  vtkIdType BrickGPUMemorySize = 0;
  std::string FallbackReason;

private:
  vtkPVBrickVertexInformation(const vtkPVBrickVertexInformation&) = delete;
  void operator=(const vtkPVBrickVertexInformation&) = delete;
};

#endif
