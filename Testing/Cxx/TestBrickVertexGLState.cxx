// The mapper leaves no OpenGL state behind: after a frame (including a cull
// and the entry/exit pass) the raw GL state VTK's vtkOpenGLState does not
// wrap equals the state VTK's own mapper leaves in the same scene, and
// VTK's state cache agrees with the real state: per-buffer blend equations,
// rasteriser discard, depth clamping, the bound program (and the shader
// cache's record of it), transform feedback object and buffers, array
// buffer, vertex array, the active texture unit (VTK's cache agrees) and the
// texture units still allocated, viewport, draw/read framebuffers, and no GL
// error pending.
#include "bvTestRendering.h"

#include "vtkBrickVertexVolumeMapper.h"
#include "vtkSparseVolumeSource.h"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureUnitManager.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <iostream>
#include <map>
#include <string>

namespace
{
std::map<std::string, long> RawState(vtkOpenGLRenderWindow* window)
{
  std::map<std::string, long> s;
  auto get = [](GLenum name) {
    GLint v = 0;
    glGetIntegerv(name, &v);
    return static_cast<long>(v);
  };
  for (GLuint i = 0; i < 8; ++i)
  {
    GLint rgb = 0, alpha = 0;
    glGetIntegeri_v(GL_BLEND_EQUATION_RGB, i, &rgb);
    glGetIntegeri_v(GL_BLEND_EQUATION_ALPHA, i, &alpha);
    s["blend equation rgb, buffer " + std::to_string(i)] = rgb;
    s["blend equation alpha, buffer " + std::to_string(i)] = alpha;
  }
  s["rasterizer discard"] = glIsEnabled(GL_RASTERIZER_DISCARD);
  s["depth clamp"] = glIsEnabled(GL_DEPTH_CLAMP);
  s["transform feedback binding"] = get(GL_TRANSFORM_FEEDBACK_BINDING);
  s["transform feedback buffer binding"] = get(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING);
  GLint indexed = 0;
  glGetIntegeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 0, &indexed);
  s["transform feedback buffer 0"] = indexed;
  s["array buffer"] = get(GL_ARRAY_BUFFER_BINDING);
  s["vertex array"] = get(GL_VERTEX_ARRAY_BINDING);
  GLint cachedUnit = 0;
  window->GetState()->vtkglGetIntegerv(GL_ACTIVE_TEXTURE, &cachedUnit);
  s["active texture matches the cache"] = cachedUnit == get(GL_ACTIVE_TEXTURE);
  vtkTextureUnitManager* units = window->GetTextureUnitManager();
  long allocated = 0;
  for (int u = 0; u < units->GetNumberOfTextureUnits(); ++u)
  {
    allocated += units->IsAllocated(u) ? 1 : 0;
  }
  s["texture units still allocated"] = allocated;
  vtkShaderProgram* last = window->GetShaderCache()->GetLastShaderBound();
  s["current program is the shader cache's"] =
    get(GL_CURRENT_PROGRAM) == (last ? static_cast<long>(last->GetHandle()) : 0);
  // VTK's cache against the real state.
  GLint cached[4], real[4];
  window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, cached);
  glGetIntegerv(GL_VIEWPORT, real);
  s["viewport matches the cache"] = std::equal(cached, cached + 4, real);
  s["blend matches the cache"] = (glIsEnabled(GL_BLEND) != 0) == window->GetState()->GetEnumState(GL_BLEND);
  s["depth test matches the cache"] =
    (glIsEnabled(GL_DEPTH_TEST) != 0) == window->GetState()->GetEnumState(GL_DEPTH_TEST);
  s["draw framebuffer"] = get(GL_DRAW_FRAMEBUFFER_BINDING);
  s["read framebuffer"] = get(GL_READ_FRAMEBUFFER_BINDING);
  s["gl error"] = static_cast<long>(glGetError());
  return s;
}

std::map<std::string, long> StateAfter(vtkOpenGLGPUVolumeRayCastMapper* mapper)
{
  vtkNew<vtkSparseVolumeSource> source;
  source->SetDimensions(64, 64, 48);
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetAutoAdjustSampleDistances(0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(180, 0.0);
  opacity->AddPoint(230, 0.6);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  auto window = bvtest::NewRenderWindow(96, 96);
  window->AddRenderer(renderer);
  window->Render();
  opacity->AddPoint(200, 0.05); // an edit: the next frame re-culls
  window->Render();
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  gl->MakeCurrent();
  return RawState(gl);
}
} // namespace

int TestBrickVertexGLState(int, char*[])
{
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> vtkMapper;
  vtkNew<vtkBrickVertexVolumeMapper> ours;
  const auto expected = StateAfter(vtkMapper);
  const auto got = StateAfter(ours);
  if (!ours->GetSkippingActive() || ours->GetCullCount() != 2)
  {
    std::cerr << "ERROR: the frames did not skip and re-cull (" << ours->GetFallbackReason()
              << ", " << ours->GetCullCount() << " culls)\n";
    return 1;
  }
  int failures = 0;
  for (const auto& entry : expected)
  {
    const long value = got.at(entry.first);
    const bool framebuffer = entry.first.find("framebuffer") != std::string::npos;
    // Framebuffer names differ between two windows; that they are VTK's own
    // (not 0 and not one of ours) is what matters: both windows render
    // offscreen into VTK's framebuffer.
    const bool same = framebuffer ? (value != 0) == (entry.second != 0) : value == entry.second;
    std::cout << (same ? "  ok   " : "  DIFF ") << entry.first << ": " << value
              << " (VTK's mapper: " << entry.second << ")\n";
    failures += same ? 0 : 1;
  }
  if (failures)
  {
    std::cerr << "ERROR: " << failures << " pieces of GL state differ from VTK's mapper\n";
  }
  return failures ? 1 : 0;
}
