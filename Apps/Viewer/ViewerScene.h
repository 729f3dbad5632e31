// ViewerScene: what the viewer draws, in one vtkRenderer.
//
// - the volume, rendered by vtkBrickVertexVolumeMapper (fixed sample
//   distance, no jitter, no automatic adjustment: frames are reproducible and
//   skipping on and off render the same image);
// - the surviving bricks of the last cull as a wireframe (read back with
//   GetVisibleBrickIndices when the cull changes);
// - the entry/exit view (the paper's Fig. 4, top and middle rows): each
//   pixel's nearest entry or farthest exit position over the visible bricks,
//   from GetEntryExitImage, as colour (x, y, z over the volume's bounds);
// - on-screen figures and the key list (text).
//
// Render() draws one displayed frame. The volume pass is what it times. The
// entry/exit view needs that pass's read-back, and a new wireframe that pass's
// cull, so in those cases the volume pass is drawn without swapping and a
// second pass shows the result.
#ifndef bvviewer_ViewerScene_h
#define bvviewer_ViewerScene_h

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkActor2D;
class vtkBrickVertexVolumeMapper;
class vtkCamera;
class vtkColorTransferFunction;
class vtkImageData;
class vtkImageMapper;
class vtkMatrix4x4;
class vtkPiecewiseFunction;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;
class vtkVolume;
class vtkVolumeProperty;

namespace bvviewer
{

struct Volume;

class ViewerScene
{
public:
  enum class EntryExitView
  {
    Off,
    Entry,
    Exit
  };

  ViewerScene();
  ~ViewerScene();
  ViewerScene(const ViewerScene&) = delete;
  ViewerScene& operator=(const ViewerScene&) = delete;

  /// Add the scene's renderer to `window`.
  void SetRenderWindow(vtkRenderWindow* window);

  /// Show `volume`; `sampleDistance` 0 means half the smallest spacing.
  void SetVolume(const Volume& volume, double sampleDistance);

  vtkBrickVertexVolumeMapper* GetMapper() const;
  vtkPiecewiseFunction* GetOpacity() const;
  vtkColorTransferFunction* GetColor() const;
  vtkRenderer* GetRenderer() const;
  vtkCamera* GetCamera() const;

  ///@{
  /// Camera: a named view (iso, front, back, left, right, top, bottom; false
  /// if unknown) of what the opacity function leaves visible: the bricks the
  /// cull keeps (CameraFraming; a coarse, undisplayed frame culls first), or
  /// the whole volume when there are none to read (nothing visible, a
  /// fallback). And the bookkeeping after any move.
  bool SetView(const std::string& name);
  /// Bricks whose values reach no opacity of at least this much are left out
  /// of the framing (faint haze around the object); 0 frames every visible
  /// brick.
  void SetSignificantOpacity(double opacity) { this->SignificantOpacity = opacity; }
  void ResetCamera() { this->SetView("iso"); }
  void CameraMoved();
  /// Move the view by fractions of its height.
  void Pan(double dx, double dy);
  ///@}

  ///@{
  void SetEntryExitView(EntryExitView view);
  EntryExitView GetEntryExitView() const { return this->View; }
  static const char* ViewName(EntryExitView view);
  /// Why the entry/exit view last showed the volume instead ("" if it did not).
  const std::string& GetEntryExitNote() const { return this->EntryExitNote; }
  ///@}

  ///@{
  void SetShowBricks(bool show);
  bool GetShowBricks() const { return this->ShowBricks; }
  ///@}

  ///@{
  /// On-screen text: the figures (top left) and the key list (bottom left).
  void SetHUDText(bool show, const std::string& text);
  void SetHelpText(bool show, const std::string& text);
  ///@}

  /// Render one displayed frame; returns the volume pass's milliseconds
  /// (finished on the GPU).
  double Render();

  /// The float read-back behind the last entry/exit frame: RGBA per pixel,
  /// rows bottom to top, RGB the world position, A 1 where a visible brick
  /// lies on the ray (RGB NaN otherwise). False if no such frame was shown.
  bool GetEntryExitPixels(int& width, int& height, std::vector<float>& rgba) const;

private:
  bool UpdateEntryExit();
  /// Culls with the current opacity (an undisplayed frame at a coarse image
  /// sample distance, with skipping on) and returns the world centres of the
  /// visible bricks (those reaching SignificantOpacity where any does;
  /// outliers dropped) and their radius. False if there are none to read.
  bool VisibleBrickCentres(std::vector<double>& centres, double& radius);
  /// Drop from `ijk` the bricks whose value range reaches no opacity of at
  /// least SignificantOpacity (unless that would drop all of them).
  void KeepSignificant(std::vector<int>& ijk);
  /// Renders an undisplayed coarse frame (no overlays) and returns the box
  /// of what it shows (CameraFraming::ImageBox). False if nothing shows.
  bool VisibleImageBox(double box[4], double full[4] = nullptr);
  /// The volume's eight corners in world coordinates.
  void BoxCorners(std::vector<double>& corners) const;
  bool UpdateBrickWireframe();

  vtkRenderWindow* Window = nullptr;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> VolumeProp;
  vtkSmartPointer<vtkBrickVertexVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkColorTransferFunction> Color;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkMatrix4x4> Pose;

  double SignificantOpacity = 0.0;
  bool ShowBricks = false;
  vtkNew<vtkPolyData> Bricks;
  vtkNew<vtkActor> BricksActor;
  int BricksCullCount = -1;
  int BricksBrickSize = -1;

  EntryExitView View = EntryExitView::Off;
  std::string EntryExitNote;
  vtkNew<vtkImageData> EntryExitColors;
  vtkNew<vtkImageMapper> EntryExitMapper;
  vtkNew<vtkActor2D> EntryExitActor;
  int EntryExitSize[2] = { 0, 0 };
  std::vector<float> EntryExitFloats;

  vtkNew<vtkTextActor> HUD;
  vtkNew<vtkTextActor> Help;
};

} // namespace bvviewer

#endif
