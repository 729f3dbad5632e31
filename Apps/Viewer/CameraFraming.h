// CameraFraming: where the camera goes so that what is visible fills the
// window, centred.
//
// The viewer frames the bricks that survived the last cull (what the opacity
// function can show), not the volume's box: a sparse scan's object is often
// a small or off-centre part of its box. Fit() places a perspective camera
// looking in a given direction so that the points' projections (each a
// sphere of the given radius) are centred and span `fill` of the window
// along the limiting axis, by a few fixed-point steps (centre the projected
// extent, then scale the distance by extent / fill). MainRange() drops
// outliers first: along each axis, runs of occupied slabs at either end
// that are cut off from the rest by an empty slab and hold under 1 % of the
// bricks (a speck of noise far from the object). ImageBox() and Refine()
// then correct the fit from a rendered frame: the bricks bound what can be
// visible, but faint haze can make the object itself smaller.
#ifndef bvviewer_CameraFraming_h
#define bvviewer_CameraFraming_h

#include <vector>

class vtkCamera;

namespace bvviewer
{

class CameraFraming
{
public:
  /// Place `camera` (perspective, at its view angle) on the line through the
  /// fitted focal point along `direction` (from the focal point towards the
  /// camera), with `up` orthogonalised against it. `points` holds x y z
  /// triples; `aspect` is the window's width / height. Returns false (and
  /// leaves the camera) when there is no point or the direction is zero.
  static bool Fit(vtkCamera* camera, const std::vector<double>& points, double radius,
    const double direction[3], const double up[3], double aspect, double fill);

  /// Per axis, the index range [lo, hi] of `ijk` (i j k triples) without
  /// outlying runs (see above). False if `ijk` is empty.
  static bool MainRange(const std::vector<int>& ijk, int lo[3], int hi[3]);

  /// The box of what an image shows, in window coordinates from -1 to 1
  /// (x0 x1 y0 y1, y up): pixels (RGB, rows bottom up) at least a tenth as
  /// bright as the brightest, without the dimmest 0.5 % of their rows and
  /// columns at either side; `full` (if given), the box of all those pixels.
  /// False if (almost) nothing shows.
  static bool ImageBox(
    const unsigned char* rgb, int width, int height, double box[4], double full[4] = nullptr);

  /// Move `camera` sideways so that `box` (as ImageBox's, seen through this
  /// camera) is centred, and along its view so that it spans `fill` of the
  /// window, and so that `full` (if given: ImageBox's box of every bright
  /// pixel) stays within FullFill of it about that centre (a thin limb the
  /// trimmed box leaves out must not be cut off); at most 4x nearer or
  /// farther per call. False, and the camera left, if it already is (within
  /// 2 %) or the box is empty.
  static bool Refine(vtkCamera* camera, const double box[4], double aspect, double fill,
    const double full[4] = nullptr);

  /// The fraction of the window the viewer's framing fills, and the most of
  /// it the outermost bright pixel may reach (a margin for the coarse frame
  /// the framing measures on).
  static constexpr double DefaultFill = 0.85;
  static constexpr double FullFill = 0.94;
};

} // namespace bvviewer

#endif
