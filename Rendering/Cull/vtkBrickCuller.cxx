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
#include "vtkBrickSurvivorVS.h"
#include "vtkBrickVisibilityTest.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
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

// A survivor is its brick index, one float (exact below 2^24).
constexpr vtkIdType MaximumNumberOfBricks = vtkIdType(1) << 24;

// The data's own 8- or 16-bit values are stored exactly (decoded on the GPU
// as VTK's shader computes t, see EncodeExact); other types as the
// conservative table coordinates themselves (vtkBrickScalarMapping::MapLow,
// MapHigh), in float.
int CodeBits(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
    case VTK_SIGNED_CHAR:
      return 8;
    case VTK_UNSIGNED_SHORT:
    case VTK_SHORT:
      return 16;
    default:
      return 0;
  }
}

// The value of code 0: VTK's signed normalised textures clamp the most
// negative value to the next one (max(x / 127, -1)), so both share a code.
double CodeOrigin(int type)
{
  switch (type)
  {
    case VTK_SIGNED_CHAR:
      return -127.0;
    case VTK_SHORT:
      return -32767.0;
    default:
      return 0.0;
  }
}

// Codes of the data's own values (T: unsigned char or unsigned short, the
// value less the type's code origin), and per component what the GPU needs
// to repeat VTK's own float computation t = v * in_volume_scale +
// in_volume_bias from them (v: the normalised texture value; for the
// unsigned types the very value VTK's texture returns), widened by the bound
// on that rounding (vtkBrickScalarMapping::GetRoundingBound, largest at an
// end of the range), for the signed types by a few ulps more for the
// division that stands for VTK's SNORM conversion.
template <typename T>
void EncodeExact(std::vector<T>& codes, vtkDataArray* ranges, int numberOfComponents,
  vtkBrickScalarMapping* const* mappings, float* decode, float* margin)
{
  const vtkIdType n = ranges->GetNumberOfTuples();
  const double top = static_cast<double>(std::numeric_limits<T>::max());
  const double origin = CodeOrigin(ranges->GetDataType());
  const double last = origin + top - (origin < 0 ? 1.0 : 0.0);
  codes.resize(static_cast<size_t>(n) * numberOfComponents * 2);
  for (int c = 0; c < numberOfComponents; ++c)
  {
    const float scale = mappings[c]->GetShaderScale();
    decode[2 * c] = scale;
    decode[2 * c + 1] = mappings[c]->GetShaderBias();
    const double ulp = std::ldexp(1.0, -24);
    margin[c] = static_cast<float>(
      std::max(mappings[c]->GetRoundingBound(origin), mappings[c]->GetRoundingBound(last)) +
      (origin < 0 ? 4.0 * ulp * std::fabs(scale) : 0.0));
    T* out = codes.data() + static_cast<size_t>(c) * n * 2;
    for (vtkIdType b = 0; b < 2 * n; ++b)
    {
      const double x = ranges->GetComponent(b / 2, 2 * c + b % 2);
      out[b] = static_cast<T>(std::min(std::max(x, origin), last) - origin);
    }
  }
}

// The table coordinates themselves (any other type).
void EncodeCoordinates(std::vector<float>& codes, vtkDataArray* ranges, int numberOfComponents,
  vtkBrickScalarMapping* const* mappings)
{
  const vtkIdType n = ranges->GetNumberOfTuples();
  codes.resize(static_cast<size_t>(n) * numberOfComponents * 2);
  for (int c = 0; c < numberOfComponents; ++c)
  {
    float* out = codes.data() + static_cast<size_t>(c) * n * 2;
    for (vtkIdType b = 0; b < 2 * n; ++b)
    {
      const double x = ranges->GetComponent(b / 2, 2 * c + b % 2);
      out[b] = static_cast<float>(b % 2 == 0 ? mappings[c]->MapLow(x) : mappings[c]->MapHigh(x));
    }
  }
}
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
  if (!this->VisibleBricks)
  {
    this->VisibleBricks = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->VisibleBricks->SetType(vtkOpenGLBufferObject::ArrayBuffer);
    this->OccupancyVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  if (!this->TransformFeedbackHandle)
  {
    glGenTransformFeedbacks(1, &this->TransformFeedbackHandle);
    glGenQueries(1, &this->CountQuery);
    glGenVertexArrays(1, &this->CullVAO);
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
  if (n > MaximumNumberOfBricks)
  {
    // (The automatic size never asks for this: GridFits().)
    vtkErrorMacro("Too many bricks (" << n << ", at most " << MaximumNumberOfBricks << ").");
    return false;
  }
  GLint maximumSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maximumSize);
  if (std::max(grid[0], grid[1]) > maximumSize || grid[2] * numberOfComponents > maximumSize)
  {
    vtkErrorMacro("The brick range texture (" << grid[0] << " x " << grid[1] << " x "
                                              << grid[2] * numberOfComponents
                                              << ") exceeds GL's 3D texture size " << maximumSize
                                              << ".");
    return false;
  }
  // Per brick and component the (low, high) codes, component c in slices
  // c * grid[2] ..: 2 bytes per component for 8-bit data, 4 for 16-bit data,
  // 8 (two floats) for the rest.
  this->ExactBits = CodeBits(ranges->GetDataType());
  this->SignedDivisor = ranges->GetDataType() == VTK_SIGNED_CHAR ? 127.0f
    : ranges->GetDataType() == VTK_SHORT                       ? 32767.0f
                                                               : 0.0f;
  std::fill(this->RangeDecode, this->RangeDecode + 8, 0.0f);
  std::fill(this->RangeMargin, this->RangeMargin + 4, 0.0f);
  std::vector<unsigned char> codes8;
  std::vector<unsigned short> codes16;
  std::vector<float> coordinates;
  void* codes;
  int codeType;
  unsigned int internalFormat;
  if (this->ExactBits == 8)
  {
    EncodeExact(codes8, ranges, numberOfComponents, mappings, this->RangeDecode, this->RangeMargin);
    codes = codes8.data();
    codeType = VTK_UNSIGNED_CHAR;
    internalFormat = GL_RG8;
  }
  else if (this->ExactBits == 16)
  {
    EncodeExact(codes16, ranges, numberOfComponents, mappings, this->RangeDecode, this->RangeMargin);
    codes = codes16.data();
    codeType = VTK_UNSIGNED_SHORT;
    internalFormat = GL_RG16;
  }
  else
  {
    EncodeCoordinates(coordinates, ranges, numberOfComponents, mappings);
    codes = coordinates.data();
    codeType = VTK_FLOAT;
    internalFormat = GL_RG32F;
  }
  this->NumberOfComponents = numberOfComponents;
  vtkOpenGLClearErrorMacro();
  // A new texture each time: the format may change (8 or 16 bits).
  this->RangeTexture->ReleaseGraphicsResources(window);
  this->RangeTexture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->RangeTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->RangeTexture->SetInternalFormat(internalFormat);
  if (!this->RangeTexture->Create3DFromRaw(
        grid[0], grid[1], grid[2] * numberOfComponents, 2, codeType, codes))
  {
    vtkErrorMacro("Cannot upload the brick range texture.");
    return false;
  }
  this->RangeTexture->Deactivate();
  std::copy(grid, grid + 3, this->BrickGrid);
  // Room for every brick's index; the cull writes the survivors' into it.
  const vtkIdType survivorBytes = n * static_cast<vtkIdType>(sizeof(float));
  this->VisibleBricks->Upload(
    std::vector<float>(static_cast<size_t>(n), 0.0f), vtkOpenGLBufferObject::ArrayBuffer);
  this->Memory.Set("survivor indices", vtkBrickGPUMemory::BRICKS, survivorBytes);
  this->Memory.Set("brick ranges", vtkBrickGPUMemory::BRICKS,
    vtkBrickGPUMemory::TextureBytes(this->RangeTexture));
  this->VisibleBricks->Release();
  this->NumberOfBricks = static_cast<int>(n);
  this->NumberOfVisibleBricks = -1;
  this->CountPending = false;
  this->Culled = false;
  vtkOpenGLCheckErrorMacro("failed to upload the brick ranges");
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickCuller::GridFits(const int grid[3], int numberOfComponents, int maximum3DTextureSize)
{
  const vtkIdType n = static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2];
  return n <= MaximumNumberOfBricks && std::max(grid[0], grid[1]) <= maximum3DTextureSize &&
    static_cast<vtkIdType>(grid[2]) * numberOfComponents <= maximum3DTextureSize;
}

//------------------------------------------------------------------------------
double vtkBrickCuller::EstimateGPUMemory(vtkIdType bricks, int numberOfComponents, int dataType)
{
  const int bits = CodeBits(dataType);
  const int codeBytes = bits == 8 ? 1 : (bits == 16 ? 2 : 4);
  // Range codes (low and high per component), a survivor index (float) and
  // an occupancy texel per brick.
  return static_cast<double>(bricks) *
    (2.0 * codeBytes * numberOfComponents + sizeof(float) + 1.0);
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
  this->Memory.Set(
    "opacity prefix counts", vtkBrickGPUMemory::OTHER, vtkBrickGPUMemory::TextureBytes(this->PrefixTexture));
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
  this->RangeTexture->Activate();
  program->SetUniformi("brickRanges", this->RangeTexture->GetTextureUnit());
  const float gridSize[3] = { float(this->BrickGrid[0]), float(this->BrickGrid[1]),
    float(this->BrickGrid[2]) };
  program->SetUniform3f("brickGrid", gridSize);
  program->SetUniformi("numberOfComponents", this->NumberOfComponents);
  program->SetUniformf("maximumCode", this->ExactBits ? float((1 << this->ExactBits) - 1) : 0.0f);
  program->SetUniformf("signedDivisor", this->SignedDivisor);
  program->SetUniform2fv("rangeDecode", 4, reinterpret_cast<const float(*)[2]>(this->RangeDecode));
  program->SetUniform1fv("rangeMargin", 4, this->RangeMargin);

  // No attributes: the brick is the vertex's index (core profiles still
  // need a vertex array bound).
  glBindVertexArray(this->CullVAO);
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
  glBindVertexArray(0);
  this->RangeTexture->Deactivate();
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
    this->Memory.Set(
      "occupancy texture", vtkBrickGPUMemory::BRICKS, vtkBrickGPUMemory::TextureBytes(this->Occupancy));
    this->OccupancyFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->OccupancyFramebuffer->SetContext(window);
  }
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vtkBrickSurvivorVS, vtkBrickOccupancyFS, vtkBrickOccupancyGS);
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
    this->OccupancyVAO->AddAttributeArray(
      program, this->VisibleBricks, "visibleBrick", 0, sizeof(float), VTK_FLOAT, 1, false);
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
  std::vector<float> data(static_cast<size_t>(count));
  if (count > 0)
  {
    this->VisibleBricks->Bind();
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, data.size() * sizeof(float), data.data());
    this->VisibleBricks->Release();
  }
  const int* grid = this->BrickGrid;
  for (int i = 0; i < count; ++i)
  {
    const int b = static_cast<int>(data[i]);
    indices[3 * i] = b % grid[0];
    indices[3 * i + 1] = (b / grid[0]) % grid[1];
    indices[3 * i + 2] = b / (grid[0] * grid[1]);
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
      glDeleteVertexArrays(1, &this->CullVAO);
    }
    if (this->VisibleBricks)
    {
      this->VisibleBricks->ReleaseGraphicsResources();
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
      this->RangeTexture->ReleaseGraphicsResources(window);
    }
  }
  this->TransformFeedbackHandle = 0;
  this->CountQuery = 0;
  this->CullVAO = 0;
  this->Memory.ReleaseAll();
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
  os << indent << "Brick ranges: " << this->NumberOfComponents << " component(s), "
     << (this->ExactBits == 8 ? "the data's 8-bit values"
                              : this->ExactBits == 16 ? "the data's 16-bit values"
                                                      : "float table coordinates")
     << "\n";
  os << indent << "GPU memory:\n";
  this->Memory.Print(os, indent.GetNextIndent());
}
