// The OpenGL features the mapper builds on: a 3.2+ core context, geometry
// shaders and transform feedback (tried for real: a geometry shader drops
// points and transform feedback captures the survivors), depth clamping, and
// enough geometry-shader output for a cube per point. Fails with a message
// naming what is missing.
#include "bvTestRendering.h"

#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkRenderer.h>
#include <vtk_glew.h>

#include <iostream>
#include <string>

namespace
{
GLuint Compile(GLenum type, const char* source, std::string& log)
{
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
  {
    char text[2048];
    glGetShaderInfoLog(shader, sizeof(text), nullptr, text);
    log += text;
  }
  return shader;
}

const char* VS = "#version 150\nin float value;\nout float vValue;\n"
                 "void main() { vValue = value; }\n";
const char* GS = "#version 150\nlayout(points) in;\nlayout(points, max_vertices = 1) out;\n"
                 "in float vValue[];\nout float kept;\n"
                 "void main() { if (vValue[0] > 0.5) { kept = vValue[0]; EmitVertex(); } }\n";
} // namespace

int TestGLCapabilities(int, char*[])
{
  auto window = bvtest::NewRenderWindow(32, 32);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  window->Render();
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!glWindow)
  {
    std::cerr << "ERROR: not an OpenGL render window\n";
    return 1;
  }
  glWindow->MakeCurrent();
  int failures = 0;

  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  std::cout << "GL_VERSION " << glGetString(GL_VERSION) << ", GL_RENDERER "
            << glGetString(GL_RENDERER) << "\n";
  if (major * 10 + minor < 32 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT))
  {
    std::cerr << "ERROR: need an OpenGL 3.2+ core context, got " << major << "." << minor
              << (profile & GL_CONTEXT_CORE_PROFILE_BIT ? " core" : " compatibility") << "\n";
    ++failures;
  }
  GLint maxGeometryVertices = 0;
  glGetIntegerv(GL_MAX_GEOMETRY_OUTPUT_VERTICES, &maxGeometryVertices);
  if (maxGeometryVertices < 24)
  {
    std::cerr << "ERROR: geometry shaders emit at most " << maxGeometryVertices
              << " vertices; a brick cube needs 24\n";
    ++failures;
  }
  if (!GLEW_ARB_depth_clamp && major * 10 + minor < 32)
  {
    std::cerr << "ERROR: no depth clamping (ARB_depth_clamp)\n";
    ++failures;
  }
  if (!GLEW_ARB_transform_feedback2 && major < 4)
  {
    std::cerr << "ERROR: no glDrawTransformFeedback (ARB_transform_feedback2)\n";
    ++failures;
  }

  // A real transform-feedback run through a geometry shader.
  std::string log;
  GLuint program = glCreateProgram();
  GLuint vs = Compile(GL_VERTEX_SHADER, VS, log);
  GLuint gs = Compile(GL_GEOMETRY_SHADER, GS, log);
  glAttachShader(program, vs);
  glAttachShader(program, gs);
  const char* varyings[] = { "kept" };
  glTransformFeedbackVaryings(program, 1, varyings, GL_INTERLEAVED_ATTRIBS);
  glBindAttribLocation(program, 0, "value");
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked)
  {
    char text[2048];
    glGetProgramInfoLog(program, sizeof(text), nullptr, text);
    log += text;
  }
  if (!log.empty() || !linked)
  {
    std::cerr << "ERROR: geometry shader with transform feedback does not build:\n" << log << "\n";
    return 1;
  }
  const float values[6] = { 0.1f, 0.9f, 0.2f, 0.7f, 0.6f, 0.3f };
  GLuint buffers[2], vao = 0, query = 0;
  glGenBuffers(2, buffers);
  glGenVertexArrays(1, &vao);
  glGenQueries(1, &query);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof(values), values, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[1]);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, sizeof(values), nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]);
  glUseProgram(program);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, 6);
  glEndTransformFeedback();
  glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
  glDisable(GL_RASTERIZER_DISCARD);
  GLuint written = 0;
  glGetQueryObjectuiv(query, GL_QUERY_RESULT, &written);
  float captured[6] = { 0, 0, 0, 0, 0, 0 };
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, sizeof(float) * 3, captured);
  glUseProgram(0);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
  glDeleteQueries(1, &query);
  glDeleteVertexArrays(1, &vao);
  glDeleteBuffers(2, buffers);
  glDeleteShader(vs);
  glDeleteShader(gs);
  glDeleteProgram(program);
  glWindow->GetShaderCache()->ReleaseCurrentShader();

  if (written != 3 || captured[0] != 0.9f || captured[1] != 0.7f || captured[2] != 0.6f)
  {
    std::cerr << "ERROR: transform feedback captured " << written << " points (" << captured[0]
              << ", " << captured[1] << ", " << captured[2] << "), expected 3 (0.9, 0.7, 0.6)\n";
    ++failures;
  }
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
  {
    std::cerr << "ERROR: GL error 0x" << std::hex << error << std::dec << " left behind\n";
    ++failures;
  }
  std::cout << (failures ? "missing OpenGL features" : "all OpenGL features present") << "\n";
  return failures ? 1 : 0;
}
