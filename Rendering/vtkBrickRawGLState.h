/**
 * Scoped save/restore of the OpenGL state that vtkOpenGLState does not wrap
 * (its cache knows nothing of these, so they are saved and restored with raw
 * GL): rasterizer discard, depth clamping, and the per-draw-buffer blend
 * equations. Private to the module.
 */
#ifndef vtkBrickRawGLState_h
#define vtkBrickRawGLState_h

#include "vtk_glew.h"

namespace vtkBrickRawGLState
{

/// Enables or disables a capability for the scope, then restores it.
class ScopedCapability
{
public:
  ScopedCapability(GLenum cap, bool enable)
    : Cap(cap)
    , Was(glIsEnabled(cap) == GL_TRUE)
  {
    enable ? glEnable(cap) : glDisable(cap);
  }
  ~ScopedCapability() { this->Was ? glEnable(this->Cap) : glDisable(this->Cap); }
  ScopedCapability(const ScopedCapability&) = delete;
  ScopedCapability& operator=(const ScopedCapability&) = delete;

private:
  GLenum Cap;
  bool Was;
};

/// Saves the blend equations and restores them on every draw buffer at once
/// (the non-indexed call resets the per-buffer equations glBlendEquationi
/// sets, which VTK's cache neither tracks nor re-issues).
class ScopedBlendEquations
{
public:
  ScopedBlendEquations()
  {
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &this->RGB);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &this->Alpha);
  }
  ~ScopedBlendEquations()
  {
    glBlendEquationSeparate(static_cast<GLenum>(this->RGB), static_cast<GLenum>(this->Alpha));
  }
  ScopedBlendEquations(const ScopedBlendEquations&) = delete;
  ScopedBlendEquations& operator=(const ScopedBlendEquations&) = delete;

private:
  GLint RGB = GL_FUNC_ADD;
  GLint Alpha = GL_FUNC_ADD;
};

} // namespace vtkBrickRawGLState

#endif
