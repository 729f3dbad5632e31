/**
 * @class   vtkBrickCuller
 * @brief   Culls transparent bricks on the GPU with transform feedback.
 *
 * Holds the brick vertices (brick index and value range per component, in
 * table-lookup coordinates) in a GL buffer. Cull() runs them through a vertex
 * + geometry program with rasterisation discarded; the geometry shader keeps
 * the bricks that can change the image (vtkBrickClassifier's test, its
 * prefix counts uploaded as a texture) and transform feedback streams them
 * into a second buffer that stays on the GPU. The survivors are
 * drawn from there with glDrawTransformFeedback (vtkBrickEntryExitRenderer);
 * nothing is read back in the render path. Their number (a query result) is
 * read when a cull runs, after the glFinish that times it, so it costs no
 * extra wait; ordinary frames never wait for the GPU.
 *
 * Cull times are CPU wall-clock milliseconds around a glFinish (llvmpipe's
 * timer queries read 0 for vertex and geometry work), taken only when a cull
 * runs.
 *
 * @sa vtkBrickVisibilityTable vtkBrickEntryExitRenderer
 */
#ifndef vtkBrickCuller_h
#define vtkBrickCuller_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For members
#include "vtkWeakPointer.h"                // For the context

#include <string> // For shader sources

class vtkBrickClassifier;
class vtkBrickScalarMapping;
class vtkDataArray;
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkTextureObject;
class vtkTransformFeedback;
class vtkWindow;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickCuller : public vtkObject
{
public:
  static vtkBrickCuller* New();
  vtkTypeMacro(vtkBrickCuller, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Upload the brick vertices: one per brick of `ranges` (a
   * vtkBrickRangeBuilder result on a brick grid `grid`), the range of
   * component c (c < numberOfComponents <= 4) mapped to table coordinates by
   * mappings[c].
   */
  bool UploadBricks(vtkOpenGLRenderWindow* window, vtkDataArray* ranges, const int grid[3],
    int numberOfComponents, vtkBrickScalarMapping* const* mappings);

  /**
   * Keep the bricks `classifier` says can change the image. Returns false if
   * the GL resources could not be set up.
   */
  bool Cull(vtkOpenGLRenderWindow* window, vtkBrickClassifier* classifier);

  /**
   * The context the bricks live in (nullptr before an upload or after a
   * release).
   */
  vtkOpenGLRenderWindow* GetContext() const;

  /**
   * Number of uploaded bricks.
   */
  int GetNumberOfBricks() const { return this->NumberOfBricks; }

  /**
   * Survivors of the last Cull() (-1 if no cull ran).
   */
  int GetNumberOfVisibleBricks();

  /**
   * Wall-clock time of the last Cull() in milliseconds.
   */
  double GetLastCullTime() const { return this->LastCullTime; }

  /**
   * Whether a Cull() ran since the bricks were uploaded.
   */
  bool HasCulled() const { return this->Culled; }

  ///@{
  /**
   * The survivors, for glDrawTransformFeedback: the transform-feedback
   * object and the buffer it wrote (one vec4 per brick: index, 1).
   */
  unsigned int GetTransformFeedbackHandle() const { return this->TransformFeedbackHandle; }
  vtkOpenGLBufferObject* GetVisibleBrickBuffer();
  ///@}

  ///@{
  /**
   * The brick value ranges (table coordinates): lows and highs of up to four
   * components as two RGBA32F 3D textures on the brick grid, uploaded with
   * the bricks, and the grid's size.
   */
  vtkTextureObject* GetBrickLowTexture();
  vtkTextureObject* GetBrickHighTexture();
  const int* GetBrickGrid() const { return this->BrickGrid; }
  ///@}

  /**
   * The survivors as a 3D R8 texture on the brick grid (1 visible, 0
   * culled), drawn on the GPU from the cull's output after every cull.
   */
  vtkTextureObject* GetOccupancyTexture();

  /**
   * Make the last cull's visibility test (vtkBrickVisibilityTest.glsl: its
   * prefix-count texture and uniforms) available to `program`; call
   * ReleaseVisibilityTest() after drawing.
   */
  void BindVisibilityTest(vtkShaderProgram* program);
  void ReleaseVisibilityTest();

  /**
   * `source` with the line "//BrickVertex::VisibilityTest" replaced by the
   * visibility test, bool brickVisible(vec4 low, vec4 high).
   */
  static std::string InsertVisibilityTest(const char* source);

  /**
   * Read the survivors back (for tests): brick indices, 3 ints each.
   */
  bool ReadVisibleBricks(int* indices, int maxBricks);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkBrickCuller();
  ~vtkBrickCuller() override;

  bool EnsureResources(vtkOpenGLRenderWindow* window);
  bool DrawOccupancy(vtkOpenGLRenderWindow* window);

  int NumberOfBricks = 0;
  int BrickGrid[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkBrickClassifier> Classifier; // of the last cull
  int NumberOfVisibleBricks = -1;
  bool CountPending = false;
  bool Culled = false;
  double LastCullTime = 0.0;
  unsigned int TransformFeedbackHandle = 0;
  unsigned int CountQuery = 0;
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  // The same window, for ReleaseGraphicsResources(): a window being destroyed
  // has cleared its weak pointers by the time it releases resources.
  vtkWindow* ContextWindow = nullptr;
  vtkSmartPointer<vtkOpenGLBufferObject> Bricks;
  vtkSmartPointer<vtkOpenGLBufferObject> VisibleBricks;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> BricksVAO;
  vtkSmartPointer<vtkTextureObject> PrefixTexture;
  vtkSmartPointer<vtkTextureObject> LowTexture;
  vtkSmartPointer<vtkTextureObject> HighTexture;
  vtkSmartPointer<vtkTextureObject> Occupancy;
  vtkSmartPointer<vtkOpenGLFramebufferObject> OccupancyFramebuffer;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> OccupancyVAO;

private:
  vtkBrickCuller(const vtkBrickCuller&) = delete;
  void operator=(const vtkBrickCuller&) = delete;
};

#endif
