#include "vtkBrickCuller.h"

#include "vtkBrickClassifier.h"
#include "vtkBrickRawGLState.h"
#include "vtkBrickScalarMapping.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTransformFeedback.h"
#include "vtk_glew.h"

#include "vtkBrickCullFS.h"
#include "vtkBrickCullGS.h"
#include "vtkBrickCullVS.h"
#include "vtkBrickOccupancyFS.h"
#include "vtkBrickOccupancyGS.h"
#include "vtkBrickOccupancyVS.h"
#include "vtkBrickVisibilityTest.h"

#include <algorithm>
#include <chrono>
#include <vector>

vtkStandardNewMacro(vtkBrickCuller);

namespace
{
// The varying the cull captures, one object for every culler: VTK's shader
// cache re-links a program whenever the vtkTransformFeedback passed with it
// changes, so cullers sharing a window (and with it the program) must pass
// the same one.
vtkTransformFeedback* CullCapture()
{
  static vtkSmartPointer<vtkTransformFeedback> capture;
  if (!capture)
  {
    capture = vtkSmartPointer<vtkTransformFeedback>::New();
    capture->AddVarying(vtkTransformFeedback::Vertex_ClipCoordinate_F, "visibleBrick");
  }
  return capture;
}

// Brick vertex layout: index (3 floats), lows (4 floats), highs (4 floats).
constexpr int BrickVertexFloats = 11;
constexpr int VisibleBrickFloats = 4;
} // namespace

//------------------------------------------------------------------------------
vtkBrickCuller::vtkBrickCuller() = default;

//------------------------------------------------------------------------------
vtkBrickCuller::~vtkBrickCuller()
{
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->ContextWindow);
  }
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::EnsureResources(vtkOpenGLRenderWindow* window)
{
  if (this->Context && this->Context != window)
  {
    // Another context: free what lives in the old one (which makes it
    // current), then come back to the new one.
    this->ReleaseGraphicsResources(this->Context);
    window->MakeCurrent();
  }
  this->Context = window;
  this->ContextWindow = window;
  if (!this->Bricks)
  {
    this->Bricks = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Bricks->SetType(vtkOpenGLBufferObject::ArrayBuffer);
    this->VisibleBricks = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->VisibleBricks->SetType(vtkOpenGLBufferObject::ArrayBuffer);
    this->BricksVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->OccupancyVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  if (!this->TransformFeedbackHandle)
  {
    glGenTransformFeedbacks(1, &this->TransformFeedbackHandle);
    glGenQueries(1, &this->CountQuery);
  }
  if (!this->PrefixTexture)
  {
    this->PrefixTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->LowTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->HighTexture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->PrefixTexture->SetContext(window);
  this->LowTexture->SetContext(window);
  this->HighTexture->SetContext(window);
  return this->TransformFeedbackHandle != 0;
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::UploadBricks(vtkOpenGLRenderWindow* window, vtkDataArray* ranges,
  const int grid[3], int numberOfComponents, vtkBrickScalarMapping* const* mappings)
{
  if (!window || !ranges || !mappings || !this->EnsureResources(window))
  {
    return false;
  }
  const vtkIdType n = ranges->GetNumberOfTuples();
  if (n != static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2] || numberOfComponents < 1 ||
    numberOfComponents > 4 || 2 * numberOfComponents > ranges->GetNumberOfComponents())
  {
    vtkErrorMacro("Brick ranges do not match the brick grid or " << numberOfComponents
                                                                << " components.");
    return false;
  }
  std::vector<float> vertices(static_cast<size_t>(n) * BrickVertexFloats, 0.0f);
  std::vector<float> lows(static_cast<size_t>(n) * 4, 0.0f), highs(lows.size(), 0.0f);
  float* v = vertices.data();
  for (vtkIdType b = 0; b < n; ++b, v += BrickVertexFloats)
  {
    v[0] = static_cast<float>(b % grid[0]);
    v[1] = static_cast<float>((b / grid[0]) % grid[1]);
    v[2] = static_cast<float>(b / (static_cast<vtkIdType>(grid[0]) * grid[1]));
    for (int c = 0; c < numberOfComponents; ++c)
    {
      v[3 + c] = lows[4 * b + c] =
        static_cast<float>(mappings[c]->Map(ranges->GetComponent(b, 2 * c)));
      v[7 + c] = highs[4 * b + c] =
        static_cast<float>(mappings[c]->Map(ranges->GetComponent(b, 2 * c + 1)));
    }
  }
  vtkOpenGLClearErrorMacro();
  vtkTextureObject* textures[2] = { this->LowTexture, this->HighTexture };
  float* data[2] = { lows.data(), highs.data() };
  for (int t = 0; t < 2; ++t)
  {
    textures[t]->SetMinificationFilter(vtkTextureObject::Nearest);
    textures[t]->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (!textures[t]->Create3DFromRaw(grid[0], grid[1], grid[2], 4, VTK_FLOAT, data[t]))
    {
      vtkErrorMacro("Cannot upload the brick range textures.");
      return false;
    }
    textures[t]->Deactivate();
  }
  std::copy(grid, grid + 3, this->BrickGrid);
  this->Bricks->Upload(vertices, vtkOpenGLBufferObject::ArrayBuffer);
  std::vector<float> capacity(static_cast<size_t>(n) * VisibleBrickFloats, 0.0f);
  this->VisibleBricks->Upload(capacity, vtkOpenGLBufferObject::ArrayBuffer);
  this->VisibleBricks->Release();
  this->NumberOfBricks = static_cast<int>(n);
  this->NumberOfVisibleBricks = -1;
  this->CountPending = false;
  this->Culled = false;
  // The VAO is rebuilt against the program on the next cull.
  this->BricksVAO->ReleaseGraphicsResources();
  vtkOpenGLCheckErrorMacro("failed to upload brick vertices");
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::Cull(vtkOpenGLRenderWindow* window, vtkBrickClassifier* classifier)
{
  if (!window || !classifier || this->NumberOfBricks == 0 || !this->EnsureResources(window))
  {
    return false;
  }
  vtkOpenGLClearErrorMacro();
  std::vector<float> prefix;
  int width = 0, rows = 0;
  classifier->PackPrefixCounts(prefix, width, rows);
  this->PrefixTexture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->PrefixTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->PrefixTexture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->PrefixTexture->SetWrapT(vtkTextureObject::ClampToEdge);
  if (!this->PrefixTexture->Create2DFromRaw(width, rows, 1, VTK_FLOAT, prefix.data()))
  {
    vtkErrorMacro("Cannot upload the opacity prefix counts.");
    return false;
  }
  this->PrefixTexture->Deactivate();
  this->Classifier = classifier;

  glFinish();
  const auto start = std::chrono::steady_clock::now();

  const std::string gs = vtkBrickCuller::InsertVisibilityTest(vtkBrickCullGS);
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vtkBrickCullVS, vtkBrickCullFS, gs.c_str(), CullCapture());
  if (!program)
  {
    vtkErrorMacro("Cannot build the brick cull program.");
    this->PrefixTexture->Deactivate();
    return false;
  }
  this->BindVisibilityTest(program);

  this->BricksVAO->Bind();
  const size_t stride = BrickVertexFloats * sizeof(float);
  this->BricksVAO->AddAttributeArray(
    program, this->Bricks, "brickIndex", 0, stride, VTK_FLOAT, 3, false);
  this->BricksVAO->AddAttributeArray(
    program, this->Bricks, "brickLow", 3 * sizeof(float), stride, VTK_FLOAT, 4, false);
  this->BricksVAO->AddAttributeArray(
    program, this->Bricks, "brickHigh", 7 * sizeof(float), stride, VTK_FLOAT, 4, false);
  {
    vtkBrickRawGLState::ScopedCapability discard(GL_RASTERIZER_DISCARD, true);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, this->TransformFeedbackHandle);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, this->VisibleBricks->GetHandle());
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, this->CountQuery);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, this->NumberOfBricks);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  }
  this->BricksVAO->Release();
  this->ReleaseVisibilityTest();
  const bool occupancy = this->DrawOccupancy(window);

  glFinish();
  this->LastCullTime =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // The cull has finished (glFinish above): its count is ready, reading it
  // now costs no further wait.
  GLuint written = 0;
  glGetQueryObjectuiv(this->CountQuery, GL_QUERY_RESULT, &written);
  this->NumberOfVisibleBricks = static_cast<int>(written);
  this->CountPending = false;
  this->Culled = true;
  vtkOpenGLCheckErrorMacro("failed to cull bricks");
  return occupancy;
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::DrawOccupancy(vtkOpenGLRenderWindow* window)
{
  vtkOpenGLState* state = window->GetState();
  const int* grid = this->BrickGrid;
  if (!this->Occupancy || static_cast<int>(this->Occupancy->GetWidth()) != grid[0] ||
    static_cast<int>(this->Occupancy->GetHeight()) != grid[1] ||
    static_cast<int>(this->Occupancy->GetDepth()) != grid[2])
  {
    if (this->OccupancyFramebuffer)
    {
      this->OccupancyFramebuffer->ReleaseGraphicsResources(window);
    }
    if (this->Occupancy)
    {
      this->Occupancy->ReleaseGraphicsResources(window); // the old grid's texture
    }
    this->Occupancy = vtkSmartPointer<vtkTextureObject>::New();
    this->Occupancy->SetContext(window);
    this->Occupancy->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Occupancy->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (!this->Occupancy->Allocate3D(grid[0], grid[1], grid[2], 1, VTK_UNSIGNED_CHAR))
    {
      vtkErrorMacro("Cannot allocate the brick occupancy texture.");
      return false;
    }
    this->Occupancy->Deactivate();
    this->OccupancyFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->OccupancyFramebuffer->SetContext(window);
  }
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vtkBrickOccupancyVS, vtkBrickOccupancyFS, vtkBrickOccupancyGS);
  if (!program)
  {
    vtkErrorMacro("Cannot build the brick occupancy program.");
    return false;
  }
  const float gridSize[3] = { float(grid[0]), float(grid[1]), float(grid[2]) };
  program->SetUniform3f("brickGrid", gridSize);

  state->PushFramebufferBindings();
  this->OccupancyFramebuffer->Bind(GL_FRAMEBUFFER);
  // A layered attachment (every slice of the 3D texture): the geometry shader
  // picks the layer. vtkOpenGLFramebufferObject attaches single slices only.
  glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, this->Occupancy->GetHandle(), 0);
  this->OccupancyFramebuffer->ActivateDrawBuffer(0);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (complete)
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglViewport(0, 0, grid[0], grid[1]);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    const float none[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    glClearBufferfv(GL_COLOR, 0, none);
    this->OccupancyVAO->Bind();
    this->OccupancyVAO->AddAttributeArray(program, this->VisibleBricks, "visibleBrick", 0,
      VisibleBrickFloats * sizeof(float), VTK_FLOAT, 4, false);
    glDrawTransformFeedback(GL_POINTS, this->TransformFeedbackHandle);
    this->OccupancyVAO->Release();
  }
  glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0, 0);
  state->PopFramebufferBindings();
  if (!complete)
  {
    vtkErrorMacro("The brick occupancy framebuffer is incomplete.");
  }
  return complete;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkBrickCuller::GetOccupancyTexture()
{
  return this->Occupancy;
}

//------------------------------------------------------------------------------
std::string vtkBrickCuller::InsertVisibilityTest(const char* source)
{
  std::string text = source;
  vtkShaderProgram::Substitute(text, "//BrickVertex::VisibilityTest", vtkBrickVisibilityTest);
  return text;
}

//------------------------------------------------------------------------------
void vtkBrickCuller::BindVisibilityTest(vtkShaderProgram* program)
{
  this->PrefixTexture->Activate();
  this->Classifier->SetUniforms(program, this->PrefixTexture->GetTextureUnit());
}

//------------------------------------------------------------------------------
void vtkBrickCuller::ReleaseVisibilityTest()
{
  this->PrefixTexture->Deactivate();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkBrickCuller::GetBrickLowTexture()
{
  return this->LowTexture;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkBrickCuller::GetBrickHighTexture()
{
  return this->HighTexture;
}

//------------------------------------------------------------------------------
int vtkBrickCuller::GetNumberOfVisibleBricks()
{
  if (this->CountPending && this->Context && this->CountQuery)
  {
    this->Context->MakeCurrent();
    GLuint written = 0;
    glGetQueryObjectuiv(this->CountQuery, GL_QUERY_RESULT, &written);
    this->NumberOfVisibleBricks = static_cast<int>(written);
    this->CountPending = false;
  }
  return this->NumberOfVisibleBricks;
}

//------------------------------------------------------------------------------
vtkOpenGLRenderWindow* vtkBrickCuller::GetContext() const
{
  return this->Context;
}

//------------------------------------------------------------------------------
vtkOpenGLBufferObject* vtkBrickCuller::GetVisibleBrickBuffer()
{
  return this->VisibleBricks;
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::ReadVisibleBricks(int* indices, int maxBricks)
{
  const int count = this->GetNumberOfVisibleBricks();
  if (count < 0 || count > maxBricks || !this->Context)
  {
    return false;
  }
  this->Context->MakeCurrent();
  std::vector<float> data(static_cast<size_t>(count) * VisibleBrickFloats);
  if (count > 0)
  {
    this->VisibleBricks->Bind();
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, data.size() * sizeof(float), data.data());
    this->VisibleBricks->Release();
  }
  for (int i = 0; i < count; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      indices[3 * i + k] = static_cast<int>(data[VisibleBrickFloats * i + k]);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickCuller::ReleaseGraphicsResources(vtkWindow* window)
{
  if (window && window != this->ContextWindow)
  {
    return; // nothing of ours lives in that window's context
  }
  // (No window: the context is gone; forget the names.)
  if (window)
  {
    static_cast<vtkOpenGLRenderWindow*>(window)->MakeCurrent();
    if (this->TransformFeedbackHandle)
    {
      glDeleteTransformFeedbacks(1, &this->TransformFeedbackHandle);
      glDeleteQueries(1, &this->CountQuery);
    }
    if (this->Bricks)
    {
      this->Bricks->ReleaseGraphicsResources();
      this->VisibleBricks->ReleaseGraphicsResources();
      this->BricksVAO->ReleaseGraphicsResources();
      this->OccupancyVAO->ReleaseGraphicsResources();
    }
    if (this->Occupancy)
    {
      this->Occupancy->ReleaseGraphicsResources(window);
      this->OccupancyFramebuffer->ReleaseGraphicsResources(window);
    }
    if (this->PrefixTexture)
    {
      this->PrefixTexture->ReleaseGraphicsResources(window);
      this->LowTexture->ReleaseGraphicsResources(window);
      this->HighTexture->ReleaseGraphicsResources(window);
    }
  }
  this->TransformFeedbackHandle = 0;
  this->CountQuery = 0;
  this->Occupancy = nullptr;
  this->OccupancyFramebuffer = nullptr;
  this->NumberOfBricks = 0;
  this->NumberOfVisibleBricks = -1;
  this->CountPending = false;
  this->Culled = false;
  this->Context = nullptr;
  this->ContextWindow = nullptr;
}

//------------------------------------------------------------------------------
void vtkBrickCuller::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBricks: " << this->NumberOfBricks << "\n";
  os << indent << "NumberOfVisibleBricks: " << this->NumberOfVisibleBricks
     << (this->CountPending ? " (not read back yet)" : "") << "\n";
  os << indent << "LastCullTime: " << this->LastCullTime << " ms\n";
}
