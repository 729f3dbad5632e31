#include "vtkBrickCuller.h"

#include "vtkBrickRawGLState.h"
#include "vtkBrickScalarMapping.h"
#include "vtkBrickVisibilityTable.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTransformFeedback.h"
#include "vtk_glew.h"

#include "vtkBrickCullFS.h"
#include "vtkBrickCullGS.h"
#include "vtkBrickCullVS.h"
#include "vtkBrickVisibilityTest.h"

#include <algorithm>
#include <chrono>
#include <vector>

vtkStandardNewMacro(vtkBrickCuller);

namespace
{
// Brick vertex layout: index (3 floats), range (2 floats).
constexpr int BrickVertexFloats = 5;
constexpr int VisibleBrickFloats = 4;
} // namespace

//------------------------------------------------------------------------------
vtkBrickCuller::vtkBrickCuller() = default;

//------------------------------------------------------------------------------
vtkBrickCuller::~vtkBrickCuller()
{
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::EnsureResources(vtkOpenGLRenderWindow* window)
{
  if (this->Context && this->Context != window)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
  this->Context = window;
  if (!this->Bricks)
  {
    this->Bricks = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Bricks->SetType(vtkOpenGLBufferObject::ArrayBuffer);
    this->VisibleBricks = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->VisibleBricks->SetType(vtkOpenGLBufferObject::ArrayBuffer);
    this->BricksVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->Capture = vtkSmartPointer<vtkTransformFeedback>::New();
    this->Capture->AddVarying(vtkTransformFeedback::Vertex_ClipCoordinate_F, "visibleBrick");
  }
  if (!this->TransformFeedbackHandle)
  {
    glGenTransformFeedbacks(1, &this->TransformFeedbackHandle);
    glGenQueries(1, &this->CountQuery);
  }
  if (!this->PrefixTexture)
  {
    this->PrefixTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->RangeTexture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->PrefixTexture->SetContext(window);
  this->RangeTexture->SetContext(window);
  return this->TransformFeedbackHandle != 0;
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::UploadBricks(vtkOpenGLRenderWindow* window, vtkDataArray* ranges,
  const int grid[3], int component, vtkBrickScalarMapping* mapping)
{
  if (!window || !ranges || !mapping || !this->EnsureResources(window))
  {
    return false;
  }
  const vtkIdType n = ranges->GetNumberOfTuples();
  if (n != static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2] ||
    2 * component + 1 >= ranges->GetNumberOfComponents())
  {
    vtkErrorMacro("Brick ranges do not match the brick grid or component " << component << ".");
    return false;
  }
  std::vector<float> vertices(static_cast<size_t>(n) * BrickVertexFloats);
  std::vector<float> texels(static_cast<size_t>(n) * 2);
  float* v = vertices.data();
  for (vtkIdType b = 0; b < n; ++b, v += BrickVertexFloats)
  {
    v[0] = static_cast<float>(b % grid[0]);
    v[1] = static_cast<float>((b / grid[0]) % grid[1]);
    v[2] = static_cast<float>(b / (static_cast<vtkIdType>(grid[0]) * grid[1]));
    v[3] = texels[2 * b] = static_cast<float>(mapping->Map(ranges->GetComponent(b, 2 * component)));
    v[4] = texels[2 * b + 1] =
      static_cast<float>(mapping->Map(ranges->GetComponent(b, 2 * component + 1)));
  }
  vtkOpenGLClearErrorMacro();
  this->RangeTexture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->RangeTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (!this->RangeTexture->Create3DFromRaw(grid[0], grid[1], grid[2], 2, VTK_FLOAT, texels.data()))
  {
    vtkErrorMacro("Cannot upload the brick range texture.");
    return false;
  }
  this->RangeTexture->Deactivate();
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
bool vtkBrickCuller::Cull(vtkOpenGLRenderWindow* window, vtkBrickVisibilityTable* table)
{
  if (!window || !table || table->GetWidth() <= 0 || this->NumberOfBricks == 0 ||
    !this->EnsureResources(window))
  {
    return false;
  }
  vtkOpenGLClearErrorMacro();
  const auto& prefix = table->GetPrefixCounts();
  this->PrefixTexture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->PrefixTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->PrefixTexture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->PrefixTexture->SetWrapT(vtkTextureObject::ClampToEdge);
  if (!this->PrefixTexture->Create2DFromRaw(table->GetWidth(), 1, 1, VTK_FLOAT,
        const_cast<float*>(prefix.data())))
  {
    vtkErrorMacro("Cannot upload the opacity prefix table.");
    return false;
  }

  glFinish();
  const auto start = std::chrono::steady_clock::now();

  this->TableWidth = table->GetWidth();
  this->TableLinear = table->GetLinear();
  const std::string gs = vtkBrickCuller::InsertVisibilityTest(vtkBrickCullGS);
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vtkBrickCullVS, vtkBrickCullFS, gs.c_str(), this->Capture);
  if (!program)
  {
    vtkErrorMacro("Cannot build the brick cull program.");
    this->PrefixTexture->Deactivate();
    return false;
  }
  this->BindVisibilityTest(program);

  this->BricksVAO->Bind();
  this->BricksVAO->AddAttributeArray(program, this->Bricks, "brickIndex", 0,
    BrickVertexFloats * sizeof(float), VTK_FLOAT, 3, false);
  this->BricksVAO->AddAttributeArray(program, this->Bricks, "brickRange", 3 * sizeof(float),
    BrickVertexFloats * sizeof(float), VTK_FLOAT, 2, false);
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
  return true;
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
  program->SetUniformi("prefixCounts", this->PrefixTexture->GetTextureUnit());
  program->SetUniformi("tableWidth", this->TableWidth);
  program->SetUniformi("linearLookup", this->TableLinear ? 1 : 0);
  program->SetUniformf("texelTolerance",
    static_cast<float>(vtkBrickVisibilityTable::TexelTolerance(this->TableWidth)));
}

//------------------------------------------------------------------------------
void vtkBrickCuller::ReleaseVisibilityTest()
{
  this->PrefixTexture->Deactivate();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkBrickCuller::GetBrickRangeTexture()
{
  return this->RangeTexture;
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
  if (this->Context && window == this->Context)
  {
    this->Context->MakeCurrent();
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
    }
    if (this->PrefixTexture)
    {
      this->PrefixTexture->ReleaseGraphicsResources(window);
      this->RangeTexture->ReleaseGraphicsResources(window);
    }
  }
  this->TransformFeedbackHandle = 0;
  this->CountQuery = 0;
  this->NumberOfBricks = 0;
  this->NumberOfVisibleBricks = -1;
  this->CountPending = false;
  this->Culled = false;
  this->Context = nullptr;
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
