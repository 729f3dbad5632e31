/**
 * @class   vtkBrickSampleCounter
 * @brief   GPU counters of the samples VTK's ray caster takes.
 *
 * Holds what the counting code injected by vtkBrickRayCastPass writes to:
 * three atomic counters (samples taken; of those, non-empty ones; of those
 * taken, the ones inside a surviving brick) on atomic-counter binding 0, and
 * an R32UI image of samples per pixel on image unit 0. Begin() zeroes and
 * binds them before a frame, End() unbinds them and reads the counters back
 * (a stall: counting frames are never timing frames).
 */
#ifndef vtkBrickSampleCounter_h
#define vtkBrickSampleCounter_h

#include "vtkBrickGPUMemory.h" // For the memory counts
#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For members
#include "vtkWeakPointer.h"                // For the context

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickSampleCounter : public vtkObject
{
public:
  static vtkBrickSampleCounter* New();
  vtkTypeMacro(vtkBrickSampleCounter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Zero and bind the counters and a per-pixel image of width x height.
   */
  bool Begin(vtkOpenGLRenderWindow* window, int width, int height);

  /**
   * Unbind and read the counters back.
   */
  void End();

  ///@{
  /**
   * The counts of the last frame between Begin() and End() (-1 if none).
   */
  vtkGetMacro(SamplesTaken, vtkIdType);
  vtkGetMacro(NonEmptySamples, vtkIdType);
  vtkGetMacro(InVisibleBrickSamples, vtkIdType);
  ///@}

  /**
   * Samples taken per pixel of the last counted frame (unsigned int, the ray
   * grid's size). Returns false if nothing was counted.
   */
  bool GetSamplesPerPixel(vtkImageData* output);

  /**
   * Forget the counts (a frame without counting).
   */
  void Invalidate();

  void ReleaseGraphicsResources(vtkWindow* window);

  /**
   * The GL storage of the counters, recorded where they are allocated.
   */
  const vtkBrickGPUMemory& GetGPUMemory() const { return this->Memory; }

protected:
  vtkBrickSampleCounter();
  ~vtkBrickSampleCounter() override;

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  // The same window, for ReleaseGraphicsResources(): a window being destroyed
  // has cleared its weak pointers by the time it releases resources.
  vtkWindow* ContextWindow = nullptr;
  unsigned int CounterBuffer = 0;
  vtkSmartPointer<vtkTextureObject> PerPixel;
  vtkBrickGPUMemory Memory;
  vtkIdType SamplesTaken = -1;
  vtkIdType NonEmptySamples = -1;
  vtkIdType InVisibleBrickSamples = -1;

private:
  vtkBrickSampleCounter(const vtkBrickSampleCounter&) = delete;
  void operator=(const vtkBrickSampleCounter&) = delete;
};

#endif
