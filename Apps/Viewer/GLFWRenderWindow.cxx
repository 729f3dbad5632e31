#include "GLFWRenderWindow.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace bvviewer
{

namespace
{
std::string LastGLFWError;

void OnGLFWError(int, const char* description)
{
  LastGLFWError = description ? description : "";
}

GLFWRenderWindow* Self(GLFWwindow* window)
{
  return static_cast<GLFWRenderWindow*>(glfwGetWindowUserPointer(window));
}

constexpr unsigned int GL_RENDERER_ENUM = 0x1F01; // GL_RENDERER, without GL headers here
} // namespace

//------------------------------------------------------------------------------
GLFWRenderWindow::GLFWRenderWindow()
{
  this->VTKEvents->SetClientData(this);
  this->VTKEvents->SetCallback(&GLFWRenderWindow::OnVTKEvent);
}

//------------------------------------------------------------------------------
GLFWRenderWindow::~GLFWRenderWindow()
{
  if (this->RenderWindow)
  {
    // Release VTK's GL resources while the context exists, then detach VTK
    // from it: whatever still holds VTK objects must not reach a dead context.
    if (this->Window)
    {
      glfwMakeContextCurrent(this->Window);
    }
    this->RenderWindow->Finalize();
    this->RenderWindow->SetInteractor(nullptr);
    this->RenderWindow->RemoveObserver(this->VTKEvents);
  }
  if (this->Interactor)
  {
    this->Interactor->RemoveObserver(this->VTKEvents);
    this->Interactor->SetRenderWindow(nullptr);
  }
  this->Interactor = nullptr;
  this->RenderWindow = nullptr;
  if (this->Window)
  {
    glfwDestroyWindow(this->Window);
    this->Window = nullptr;
  }
  if (this->GLFWInitialized)
  {
    glfwTerminate();
  }
}

//------------------------------------------------------------------------------
bool GLFWRenderWindow::InitializeGLFW(std::string& error)
{
  glfwSetErrorCallback(OnGLFWError);
  // glfwInit opens the X display, which fails now and then on these machines
  // when connections come in quick succession: retry for about half a second.
  constexpr int attempts = 20;
  for (int attempt = 0; attempt < attempts; ++attempt)
  {
    if (glfwInit() == GLFW_TRUE)
    {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  const char* display = std::getenv("DISPLAY");
  error = std::string("cannot open the X display '") + (display ? display : "") + "' (GLFW: " +
    LastGLFWError + "; " + std::to_string(attempts) + " attempts)";
  return false;
}

//------------------------------------------------------------------------------
bool GLFWRenderWindow::CreateContext(
  int width, int height, bool visible, const std::string& title, std::string& error)
{
  static const int versions[][2] = { { 4, 5 }, { 4, 3 }, { 4, 1 }, { 4, 0 }, { 3, 3 }, { 3, 2 } };
  for (const auto& version : versions)
  {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, version[0]);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, version[1]);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0); // VTK's own framebuffer is single-sampled too
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_ALPHA_BITS, 8);
    this->Window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (this->Window)
    {
      break;
    }
  }
  if (!this->Window)
  {
    error = "no OpenGL 3.2+ core-profile context could be created (tried 4.5 down to 3.2; "
            "GLFW: " +
      LastGLFWError + ")";
    return false;
  }
  glfwMakeContextCurrent(this->Window);
  glfwSwapInterval(0); // frames/s should measure rendering, not the display's refresh
  const int major = glfwGetWindowAttrib(this->Window, GLFW_CONTEXT_VERSION_MAJOR);
  const int minor = glfwGetWindowAttrib(this->Window, GLFW_CONTEXT_VERSION_MINOR);
  std::ostringstream description;
  description << "OpenGL " << major << "." << minor << " core";
  using GetString = const unsigned char* (*)(unsigned int);
  if (auto getString = reinterpret_cast<GetString>(glfwGetProcAddress("glGetString")))
  {
    if (const unsigned char* renderer = getString(GL_RENDERER_ENUM))
    {
      description << ", " << reinterpret_cast<const char*>(renderer);
    }
  }
  this->ContextDescription = description.str();
  if (major < 3 || (major == 3 && minor < 2))
  {
    error = "the OpenGL context is " + this->ContextDescription + "; VTK needs 3.2 or newer";
    return false;
  }
  glfwSetWindowUserPointer(this->Window, this);
  glfwSetKeyCallback(this->Window, &GLFWRenderWindow::OnKey);
  glfwSetCharCallback(this->Window, &GLFWRenderWindow::OnChar);
  glfwSetMouseButtonCallback(this->Window, &GLFWRenderWindow::OnMouseButton);
  glfwSetCursorPosCallback(this->Window, &GLFWRenderWindow::OnCursor);
  glfwSetScrollCallback(this->Window, &GLFWRenderWindow::OnScroll);
  glfwSetFramebufferSizeCallback(this->Window, &GLFWRenderWindow::OnFramebufferSize);
  glfwSetWindowRefreshCallback(this->Window, &GLFWRenderWindow::OnRefresh);
  return true;
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::SetUpVTK()
{
  int width = 0, height = 0;
  glfwGetFramebufferSize(this->Window, &width, &height);

  this->RenderWindow = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  this->RenderWindow->SetMultiSamples(0);
  this->RenderWindow->SetSize(width, height);
  this->RenderWindow->SetIsDirect(1);
  this->RenderWindow->SetSupportsOpenGL(1);
  this->RenderWindow->SetReadyForRendering(true);
  this->RenderWindow->SetMapped(1);
  this->RenderWindow->AddObserver(vtkCommand::WindowMakeCurrentEvent, this->VTKEvents);
  this->RenderWindow->AddObserver(vtkCommand::WindowIsCurrentEvent, this->VTKEvents);
  this->RenderWindow->AddObserver(vtkCommand::WindowFrameEvent, this->VTKEvents);
  this->RenderWindow->InitializeFromCurrentContext();

  this->Interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  this->Interactor->SetRenderWindow(this->RenderWindow);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  this->Interactor->SetInteractorStyle(style);
  // The style asks for renders through the interactor; the viewer renders
  // in its own loop (timed), so a request only marks the view damaged.
  this->Interactor->EnableRenderOff();
  this->Interactor->AddObserver(vtkCommand::RenderEvent, this->VTKEvents);
  this->Interactor->SetSize(width, height);
  this->Interactor->Initialize();
}

//------------------------------------------------------------------------------
bool GLFWRenderWindow::Open(
  int width, int height, bool visible, const std::string& title, std::string& error)
{
  if (!this->GLFWInitialized)
  {
    if (!InitializeGLFW(error))
    {
      return false;
    }
    this->GLFWInitialized = true;
  }
  if (!this->CreateContext(width, height, visible, title, error))
  {
    return false;
  }
  this->SetUpVTK();
  int major = 0, minor = 0;
  this->RenderWindow->GetOpenGLVersion(major, minor);
  if (major < 3 || (major == 3 && minor < 2))
  {
    error = "VTK could not initialise OpenGL in the " + this->ContextDescription + " context";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkGenericOpenGLRenderWindow* GLFWRenderWindow::GetRenderWindow() const
{
  return this->RenderWindow;
}

//------------------------------------------------------------------------------
vtkRenderWindowInteractor* GLFWRenderWindow::GetInteractor() const
{
  return this->Interactor;
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::SetKeyHandler(std::function<void(const std::string&)> handler)
{
  this->KeyHandler = std::move(handler);
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::SetDamageHandler(std::function<void()> handler)
{
  this->DamageHandler = std::move(handler);
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::SetTitle(const std::string& title)
{
  if (this->Window)
  {
    glfwSetWindowTitle(this->Window, title.c_str());
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::SetSize(int width, int height)
{
  if (!this->Window)
  {
    return;
  }
  glfwSetWindowSize(this->Window, width, height);
  // VTK follows at once (the framebuffer-size callback confirms it later).
  this->Interactor->UpdateSize(width, height);
}

//------------------------------------------------------------------------------
bool GLFWRenderWindow::ShouldClose() const
{
  return !this->Window || glfwWindowShouldClose(this->Window);
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::Close()
{
  if (this->Window)
  {
    glfwSetWindowShouldClose(this->Window, GLFW_TRUE);
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::WaitEvents(double timeout)
{
  if (timeout > 0.0)
  {
    glfwWaitEventsTimeout(timeout);
  }
  else
  {
    glfwPollEvents();
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::UpdateModifiers(int mods)
{
  this->Control = (mods & GLFW_MOD_CONTROL) != 0;
  this->Shift = (mods & GLFW_MOD_SHIFT) != 0;
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnKey(GLFWwindow* window, int key, int, int action, int mods)
{
  GLFWRenderWindow* self = Self(window);
  self->UpdateModifiers(mods);
  if (action == GLFW_RELEASE || !self->KeyHandler)
  {
    return;
  }
  // Printable keys arrive through OnChar (which knows the layout and shift).
  switch (key)
  {
    case GLFW_KEY_LEFT:
      self->KeyHandler("Left");
      break;
    case GLFW_KEY_RIGHT:
      self->KeyHandler("Right");
      break;
    case GLFW_KEY_UP:
      self->KeyHandler("Up");
      break;
    case GLFW_KEY_DOWN:
      self->KeyHandler("Down");
      break;
    case GLFW_KEY_ESCAPE:
      self->KeyHandler("Escape");
      break;
    default:
      break;
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnChar(GLFWwindow* window, unsigned int codepoint)
{
  GLFWRenderWindow* self = Self(window);
  if (self->KeyHandler && codepoint > 32 && codepoint < 127)
  {
    self->KeyHandler(std::string(1, static_cast<char>(codepoint)));
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnMouseButton(GLFWwindow* window, int button, int action, int mods)
{
  GLFWRenderWindow* self = Self(window);
  self->UpdateModifiers(mods);
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  self->SetEventPosition(x, y);
  const bool press = action == GLFW_PRESS;
  unsigned long event = 0;
  switch (button)
  {
    case GLFW_MOUSE_BUTTON_LEFT:
      event = press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
      break;
    case GLFW_MOUSE_BUTTON_MIDDLE:
      event = press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
      break;
    case GLFW_MOUSE_BUTTON_RIGHT:
      event = press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
      break;
    default:
      return;
  }
  self->Interactor->InvokeEvent(event, nullptr);
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::SetEventPosition(double x, double y)
{
  // Window coordinates to framebuffer pixels (they differ on HiDPI screens).
  int w = 1, h = 1, fw = 1, fh = 1;
  glfwGetWindowSize(this->Window, &w, &h);
  glfwGetFramebufferSize(this->Window, &fw, &fh);
  const int px = static_cast<int>(x * fw / (w > 0 ? w : 1));
  const int py = static_cast<int>(y * fh / (h > 0 ? h : 1));
  this->Interactor->SetEventInformationFlipY(px, py, this->Control, this->Shift);
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnCursor(GLFWwindow* window, double x, double y)
{
  GLFWRenderWindow* self = Self(window);
  self->SetEventPosition(x, y);
  self->Interactor->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnScroll(GLFWwindow* window, double, double dy)
{
  GLFWRenderWindow* self = Self(window);
  if (dy != 0.0)
  {
    self->Interactor->InvokeEvent(
      dy > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, nullptr);
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnFramebufferSize(GLFWwindow* window, int width, int height)
{
  GLFWRenderWindow* self = Self(window);
  if (width > 0 && height > 0)
  {
    self->Interactor->UpdateSize(width, height);
    self->RenderWindow->SetSize(width, height);
  }
  if (self->DamageHandler)
  {
    self->DamageHandler();
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnRefresh(GLFWwindow* window)
{
  GLFWRenderWindow* self = Self(window);
  if (self->DamageHandler)
  {
    self->DamageHandler();
  }
}

//------------------------------------------------------------------------------
void GLFWRenderWindow::OnVTKEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<GLFWRenderWindow*>(clientData);
  switch (event)
  {
    case vtkCommand::WindowMakeCurrentEvent:
      if (self->Window)
      {
        glfwMakeContextCurrent(self->Window);
      }
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(callData) = self->Window && glfwGetCurrentContext() == self->Window;
      break;
    case vtkCommand::WindowFrameEvent:
      // A frame rendered with SwapBuffers off is an intermediate one.
      if (self->Window && self->RenderWindow->GetSwapBuffers())
      {
        glfwSwapBuffers(self->Window);
      }
      break;
    case vtkCommand::RenderEvent:
      if (self->DamageHandler)
      {
        self->DamageHandler();
      }
      break;
    default:
      break;
  }
}

} // namespace bvviewer
