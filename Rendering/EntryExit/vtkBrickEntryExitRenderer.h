/**
 * @class   vtkBrickEntryExitRenderer
 * @brief   Rasterises the surviving bricks into per-pixel entry and exit
 *          depths.
 *
 * Draws the culled bricks straight from the cull's transform-feedback buffer
 * (glDrawTransformFeedback); a geometry shader expands each into the faces of
 * its cube that bound the visible region (a face shared with a visible
 * neighbour is neither the nearest entry nor the farthest exit of any ray;
 * the neighbours are looked up in the cull's occupancy texture), the cube grown
 * by CubeMargin voxels on every side so that the depths are conservative
 * whatever the rounding of the projection. One pass writes every face's window depth into two R32F
 * targets, blended with MIN into the entry target and MAX into the exit
 * target (measured choice, see README: one pass instead of the paper's two
 * z-inverted passes). Depth clamping keeps the parts of faces in front of the
 * near plane (at depth 0, where VTK starts its rays when the camera is inside
 * the volume). A pixel no brick covers keeps entry 2 and exit -1.
 *
 * The targets have the size of the grid VTK casts its rays on (the viewport
 * divided by ImageSampleDistance) and are looked up with normalised window
 * coordinates in the ray-cast program (vtkBrickRayCastPass).
 *
 * Minimum over all faces is the nearest entry only if the eye is outside every
 * visible brick; the mapper detects the opposite case on the CPU and then
 * starts those rays where VTK does.
 *
 * @sa vtkBrickCuller vtkBrickRayCastPass
 */
#ifndef vtkBrickEntryExitRenderer_h
#define vtkBrickEntryExitRenderer_h

#include "vtkBrickGPUMemory.h" // For the memory counts
#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For members
#include "vtkWeakPointer.h"                // For the context

class vtkBrickCuller;
class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkTextureObject;
class vtkWindow;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickEntryExitRenderer : public vtkObject
{
public:
  static vtkBrickEntryExitRenderer* New();
  vtkTypeMacro(vtkBrickEntryExitRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Growth of every brick cube, in voxels (point-index units).
   */
  static constexpr double CubeMargin = 1.0;

  ///@{
  /**
   * Growth of every brick cube in use (default CubeMargin): the mapper adds
   * the float rounding VTK's own ray set-up can make far from the origin.
   */
  vtkSetMacro(Margin, double);
  vtkGetMacro(Margin, double);
  ///@}

  /**
   * Render the survivors of `culler` into targets of `width` x `height`.
   * `indexToClip` maps point indices of the volume to clip coordinates,
   * `brickSize` is the brick edge in cells and `dimensions` the volume's point
   * dimensions. Leaves VTK's GL state (framebuffer, viewport, blending,
   * program) as it found it.
   */
  bool Render(vtkOpenGLRenderWindow* window, vtkBrickCuller* culler, vtkMatrix4x4* indexToClip,
    int brickSize, const int dimensions[3], int width, int height);

  /**
   * Make sure the targets exist (e.g. to keep samplers bound on frames that
   * do not render them).
   */
  bool Allocate(vtkOpenGLRenderWindow* window, int width, int height)
  {
    return this->EnsureTargets(window, width, height);
  }

  ///@{
  /**
   * The entry (nearest face) and exit (farthest face) window depths.
   */
  vtkTextureObject* GetEntryTexture();
  vtkTextureObject* GetExitTexture();
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window);

  /**
   * The GL storage of the targets, recorded where they are allocated.
   */
  const vtkBrickGPUMemory& GetGPUMemory() const { return this->Memory; }

protected:
  vtkBrickEntryExitRenderer();
  ~vtkBrickEntryExitRenderer() override;

  bool EnsureTargets(vtkOpenGLRenderWindow* window, int width, int height);

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  double Margin = CubeMargin;
  // The same window, for ReleaseGraphicsResources(): a window being destroyed
  // has cleared its weak pointers by the time it releases resources.
  vtkWindow* ContextWindow = nullptr;
  vtkSmartPointer<vtkTextureObject> Entry;
  vtkSmartPointer<vtkTextureObject> Exit;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> BricksVAO;
  vtkBrickGPUMemory Memory;

private:
  vtkBrickEntryExitRenderer(const vtkBrickEntryExitRenderer&) = delete;
  void operator=(const vtkBrickEntryExitRenderer&) = delete;
};

#endif
