// GLFWRenderWindow: a GLFW window with an OpenGL core context, and VTK
// rendering into it through vtkGenericOpenGLRenderWindow.
//
// VTK keeps its own framebuffer (it renders into its offscreen FBO and blits
// the result to the window's default framebuffer in Frame()); this class
// answers the generic window's MakeCurrent/IsCurrent/Frame events with GLFW
// calls and forwards GLFW's mouse input to a vtkGenericRenderWindowInteractor
// with a trackball-camera style. Keys are not given to VTK's style (its own
// key bindings would clash): they go to the key handler by name.
//
// glfwInit() opens the X display, which fails intermittently on these
// machines: it is retried briefly before giving up. The context is the newest
// core profile available from 4.5 down to 3.2; without one Open() fails.
#ifndef bvviewer_GLFWRenderWindow_h
#define bvviewer_GLFWRenderWindow_h

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>

struct GLFWwindow;
class vtkCallbackCommand;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;
class vtkRenderWindowInteractor;

namespace bvviewer
{

class GLFWRenderWindow
{
public:
  GLFWRenderWindow();
  ~GLFWRenderWindow();
  GLFWRenderWindow(const GLFWRenderWindow&) = delete;
  GLFWRenderWindow& operator=(const GLFWRenderWindow&) = delete;

  /// Open the window (hidden unless `visible`) and set up VTK in it.
  bool Open(int width, int height, bool visible, const std::string& title, std::string& error);

  vtkGenericOpenGLRenderWindow* GetRenderWindow() const;
  vtkRenderWindowInteractor* GetInteractor() const;

  /// "OpenGL 4.5 core, llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& GetContextDescription() const { return this->ContextDescription; }

  ///@{
  /// Key presses by name ("Left", "Escape", "s", "P"), and window damage
  /// (resize, expose, mouse interaction) that needs a new frame.
  void SetKeyHandler(std::function<void(const std::string&)> handler);
  void SetDamageHandler(std::function<void()> handler);
  ///@}

  void SetTitle(const std::string& title);
  void SetSize(int width, int height);
  bool ShouldClose() const;
  void Close();

  /// Process pending events, waiting at most `timeout` seconds for one.
  void WaitEvents(double timeout);

private:
  static bool InitializeGLFW(std::string& error);
  bool CreateContext(int width, int height, bool visible, const std::string& title,
    std::string& error);
  void SetUpVTK();

  // GLFW callbacks (the window's user pointer is this object).
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void OnChar(GLFWwindow* window, unsigned int codepoint);
  static void OnMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void OnCursor(GLFWwindow* window, double x, double y);
  static void OnScroll(GLFWwindow* window, double dx, double dy);
  static void OnFramebufferSize(GLFWwindow* window, int width, int height);
  static void OnRefresh(GLFWwindow* window);

  // vtkGenericOpenGLRenderWindow events.
  static void OnVTKEvent(vtkObject* caller, unsigned long event, void* self, void* callData);

  void UpdateModifiers(int mods);
  void SetEventPosition(double x, double y);

  GLFWwindow* Window = nullptr;
  bool GLFWInitialized = false;
  std::string ContextDescription;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> Interactor;
  vtkNew<vtkCallbackCommand> VTKEvents;
  std::function<void(const std::string&)> KeyHandler;
  std::function<void()> DamageHandler;
  bool Control = false;
  bool Shift = false;
};

} // namespace bvviewer

#endif
