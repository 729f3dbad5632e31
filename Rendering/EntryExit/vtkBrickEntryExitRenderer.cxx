#include "vtkBrickEntryExitRenderer.h"

#include "vtkBrickCuller.h"
#include "vtkBrickRawGLState.h"
#include "vtkMatrix4x4.h"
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
#include "vtk_glew.h"

#include "vtkBrickEntryExitFS.h"
#include "vtkBrickEntryExitGS.h"
#include "vtkBrickSurvivorVS.h"

#include <string>

vtkStandardNewMacro(vtkBrickEntryExitRenderer);

namespace
{
// "No brick on this pixel": entry beyond the far plane, exit before the near one.
const float NoEntry[4] = { 2.0f, 2.0f, 2.0f, 2.0f };
const float NoExit[4] = { -1.0f, -1.0f, -1.0f, -1.0f };

vtkSmartPointer<vtkTextureObject> NewDepthTarget(vtkOpenGLRenderWindow* window, int w, int h)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetInternalFormat(GL_R32F);
  texture->SetFormat(GL_RED);
  texture->SetDataType(GL_FLOAT);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->Allocate2D(w, h, 1, VTK_FLOAT);
  // Allocate2D leaves the texture holding a texture unit.
  texture->Deactivate();
  return texture;
}
} // namespace

//------------------------------------------------------------------------------
vtkBrickEntryExitRenderer::vtkBrickEntryExitRenderer() = default;

//------------------------------------------------------------------------------
vtkBrickEntryExitRenderer::~vtkBrickEntryExitRenderer()
{
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->ContextWindow);
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkBrickEntryExitRenderer::GetEntryTexture()
{
  return this->Entry;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkBrickEntryExitRenderer::GetExitTexture()
{
  return this->Exit;
}

//------------------------------------------------------------------------------
bool vtkBrickEntryExitRenderer::EnsureTargets(vtkOpenGLRenderWindow* window, int w, int h)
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
  vtkOpenGLState* state = window->GetState();
  if (!this->Framebuffer)
  {
    this->Entry = NewDepthTarget(window, w, h);
    this->Exit = NewDepthTarget(window, w, h);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
    state->PushFramebufferBindings();
    this->Framebuffer->Bind(GL_FRAMEBUFFER);
    this->Framebuffer->AddColorAttachment(0, this->Entry);
    this->Framebuffer->AddColorAttachment(1, this->Exit);
    this->Framebuffer->ActivateDrawBuffers(2);
    const bool complete = this->Framebuffer->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    state->PopFramebufferBindings();
    if (!complete)
    {
      vtkErrorMacro("The entry/exit framebuffer is incomplete.");
      this->ReleaseGraphicsResources(window);
      return false;
    }
    this->BricksVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  else if (static_cast<int>(this->Entry->GetWidth()) != w ||
    static_cast<int>(this->Entry->GetHeight()) != h)
  {
    state->PushFramebufferBindings();
    this->Framebuffer->Bind(GL_FRAMEBUFFER);
    this->Framebuffer->Resize(w, h);
    state->PopFramebufferBindings();
  }
  this->Memory.Set("entry/exit targets", vtkBrickGPUMemory::OTHER,
    vtkBrickGPUMemory::TextureBytes(this->Entry) + vtkBrickGPUMemory::TextureBytes(this->Exit));
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickEntryExitRenderer::Render(vtkOpenGLRenderWindow* window, vtkBrickCuller* culler,
  vtkMatrix4x4* indexToClip, int brickSize, const int dimensions[3], int width, int height)
{
  if (!window || !culler || !culler->HasCulled() || width < 1 || height < 1 ||
    !this->EnsureTargets(window, width, height))
  {
    return false;
  }
  vtkOpenGLClearErrorMacro();
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vtkBrickSurvivorVS, vtkBrickEntryExitFS, vtkBrickEntryExitGS);
  if (!program)
  {
    vtkErrorMacro("Cannot build the entry/exit program.");
    return false;
  }
  // vtkShaderProgram::SetUniformMatrix uploads row-major data untransposed,
  // so hand it the transpose to get indexToClip in GLSL.
  vtkNew<vtkMatrix4x4> transposed;
  vtkMatrix4x4::Transpose(indexToClip, transposed);
  program->SetUniformMatrix("indexToClip", transposed);
  const float cells[3] = { float(brickSize), float(brickSize), float(brickSize) };
  const float last[3] = { float(dimensions[0] - 1), float(dimensions[1] - 1),
    float(dimensions[2] - 1) };
  program->SetUniform3f("brickCells", cells);
  program->SetUniform3f("lastPoint", last);
  program->SetUniformf("margin", static_cast<float>(this->Margin));
  const int* grid = culler->GetBrickGrid();
  const float gridSize[3] = { float(grid[0]), float(grid[1]), float(grid[2]) };
  program->SetUniform3f("brickGrid", gridSize);
  vtkTextureObject* occupancy = culler->GetOccupancyTexture();
  if (!occupancy)
  {
    vtkErrorMacro("The cull left no occupancy texture.");
    return false;
  }
  occupancy->Activate();
  program->SetUniformi("brickOccupancy", occupancy->GetTextureUnit());

  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->Framebuffer->Bind(GL_FRAMEBUFFER);
  this->Framebuffer->ActivateDrawBuffers(2);
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cullFace(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    vtkBrickRawGLState::ScopedBlendEquations blendEquations;
    vtkBrickRawGLState::ScopedCapability depthClamp(GL_DEPTH_CLAMP, true);

    state->vtkglViewport(0, 0, width, height);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    glClearBufferfv(GL_COLOR, 0, NoEntry);
    glClearBufferfv(GL_COLOR, 1, NoExit);
    glBlendEquationi(0, GL_MIN);
    glBlendEquationi(1, GL_MAX);

    this->BricksVAO->Bind();
    this->BricksVAO->AddAttributeArray(program, culler->GetVisibleBrickBuffer(), "visibleBrick",
      0, sizeof(float), VTK_FLOAT, 1, false);
    glDrawTransformFeedback(GL_POINTS, culler->GetTransformFeedbackHandle());
    this->BricksVAO->Release();
  }
  state->PopFramebufferBindings();
  occupancy->Deactivate();
  vtkOpenGLCheckErrorMacro("failed to render brick entry/exit depths");
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickEntryExitRenderer::ReleaseGraphicsResources(vtkWindow* window)
{
  if (window && window != this->ContextWindow)
  {
    return; // nothing of ours lives in that window's context
  }
  // (No window: the context is gone; forget the names.)
  if (window)
  {
    static_cast<vtkOpenGLRenderWindow*>(window)->MakeCurrent();
    if (this->Framebuffer)
    {
      this->Framebuffer->ReleaseGraphicsResources(window);
    }
    if (this->Entry)
    {
      this->Entry->ReleaseGraphicsResources(window);
      this->Exit->ReleaseGraphicsResources(window);
    }
    if (this->BricksVAO)
    {
      this->BricksVAO->ReleaseGraphicsResources();
    }
  }
  this->Memory.ReleaseAll();
  this->Framebuffer = nullptr;
  this->Entry = nullptr;
  this->Exit = nullptr;
  this->BricksVAO = nullptr;
  this->Context = nullptr;
  this->ContextWindow = nullptr;
}

//------------------------------------------------------------------------------
void vtkBrickEntryExitRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Margin: " << this->Margin << " voxels\n";
  os << indent << "Targets: ";
  if (this->Entry)
  {
    os << this->Entry->GetWidth() << " x " << this->Entry->GetHeight() << "\n";
  }
  else
  {
    os << "(none)\n";
  }
}
