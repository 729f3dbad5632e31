/**
 * @class   vtkBrickCuller
 * @brief   Culls transparent bricks on the GPU with transform feedback.
 *
 * Keeps per brick only what cannot be derived: its value range per
 * component in use, in one 3D texture on the brick grid (component c in
 * slices c * grid[2] ..), at the precision the cull needs: the data's own
 * values for 8- and 16-bit data (2 or 4 bytes per brick and component,
 * decoded to table coordinates on the GPU), for other types the table
 * coordinates themselves in float (8 bytes). Cull() draws one point per brick without vertex data (the brick is
 * gl_VertexID, its position derived from it) through a vertex + geometry
 * program with rasterisation discarded; the vertex shader decodes the
 * ranges to table coordinates, the geometry shader keeps the bricks that can
 * change the image (vtkBrickClassifier's test, its prefix counts uploaded as
 * a texture) and transform feedback streams their indices (one float each)
 * into a buffer that stays on the GPU, from which the occupancy texture (one
 * byte per brick) is drawn. The survivors are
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

#include "vtkBrickGPUMemory.h" // For the memory counts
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
   * Upload the brick ranges: one per brick of `ranges` (a
   * vtkBrickRangeBuilder result on a brick grid `grid`, at most 2^24
   * bricks), the range of component c (c < numberOfComponents <= 4) mapped
   * to table coordinates by mappings[c].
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
   * object and the buffer it wrote (one float per brick: its index, x
   * fastest on the brick grid).
   */
  unsigned int GetTransformFeedbackHandle() const { return this->TransformFeedbackHandle; }
  vtkOpenGLBufferObject* GetVisibleBrickBuffer();
  ///@}

  /**
   * Bricks along each axis of the uploaded grid.
   */
  const int* GetBrickGrid() const { return this->BrickGrid; }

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

  ///@{
  /**
   * Whether UploadBricks() can take a brick grid: at most 2^24 bricks (the
   * survivors' indices are floats), and a range texture of grid[0] x
   * grid[1] x grid[2] * numberOfComponents within GL's 3D texture size.
   * EstimateGPUMemory(): the bytes UploadBricks() and the first Cull()
   * allocate per grid (range codes at the data's own 8 or 16 bits, else
   * floats; survivor indices; occupancy).
   */
  static bool GridFits(const int grid[3], int numberOfComponents, int maximum3DTextureSize);
  static double EstimateGPUMemory(vtkIdType bricks, int numberOfComponents, int dataType);
  ///@}

  /**
   * Read the survivors back (for tests): brick indices, 3 ints each.
   */
  bool ReadVisibleBricks(int* indices, int maxBricks);

  void ReleaseGraphicsResources(vtkWindow* window);

  /**
   * The GL storage this culler holds, recorded where it allocates it.
   */
  const vtkBrickGPUMemory& GetGPUMemory() const { return this->Memory; }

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
  unsigned int CullVAO = 0; // empty: the cull draws without vertex data
  int NumberOfComponents = 1;
  int ExactBits = 0; // 8 or 16: the ranges are the data's values, else coordinates
  float SignedDivisor = 0.0f; // 127 or 32767 for the signed types, else 0
  float RangeDecode[8] = {};  // per component: VTK's in_volume_scale, in_volume_bias
  float RangeMargin[4] = {};  // per component: widening of the decoded range
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  // The same window, for ReleaseGraphicsResources(): a window being destroyed
  // has cleared its weak pointers by the time it releases resources.
  vtkWindow* ContextWindow = nullptr;
  vtkSmartPointer<vtkOpenGLBufferObject> VisibleBricks;
  vtkSmartPointer<vtkTextureObject> PrefixTexture;
  vtkSmartPointer<vtkTextureObject> RangeTexture;
  vtkSmartPointer<vtkTextureObject> Occupancy;
  vtkSmartPointer<vtkOpenGLFramebufferObject> OccupancyFramebuffer;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> OccupancyVAO;
  vtkBrickGPUMemory Memory;

private:
  vtkBrickCuller(const vtkBrickCuller&) = delete;
  void operator=(const vtkBrickCuller&) = delete;
};

#endif
