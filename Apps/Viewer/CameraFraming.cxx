#include "CameraFraming.h"

#include <vtkCamera.h>
#include <vtkMath.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bvviewer
{

//------------------------------------------------------------------------------
bool CameraFraming::Fit(vtkCamera* camera, const std::vector<double>& points, double radius,
  const double direction[3], const double up[3], double aspect, double fill)
{
  const size_t n = points.size() / 3;
  double d[3] = { direction[0], direction[1], direction[2] };
  if (!camera || n == 0 || vtkMath::Normalize(d) == 0.0 || !(aspect > 0.0) || !(fill > 0.0))
  {
    return false;
  }
  // The view's axes: d towards the camera, u up, r right.
  double u[3] = { up[0], up[1], up[2] };
  const double along = vtkMath::Dot(u, d);
  for (int i = 0; i < 3; ++i)
  {
    u[i] -= along * d[i];
  }
  if (vtkMath::Normalize(u) == 0.0)
  {
    // `up` along the direction: any perpendicular will do.
    vtkMath::Perpendiculars(d, u, nullptr, 0.0);
  }
  double forward[3] = { -d[0], -d[1], -d[2] }, r[3];
  vtkMath::Cross(forward, u, r);

  // Start at the centre of the points' box, far enough for a bounding sphere.
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (size_t p = 0; p < n; ++p)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], points[3 * p + a]);
      hi[a] = std::max(hi[a], points[3 * p + a]);
    }
  }
  double c[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] = 0.5 * (lo[a] + hi[a]);
  }
  const double t = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  const double sphere = 0.5 * std::sqrt(vtkMath::Distance2BetweenPoints(lo, hi)) + radius;
  const double halfAngle = std::atan(t * std::min(1.0, aspect));
  double distance = std::max(sphere / std::sin(halfAngle), 1e-9);

  for (int step = 0; step < 12; ++step)
  {
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (size_t p = 0; p < n; ++p)
    {
      const double q[3] = { points[3 * p] - c[0], points[3 * p + 1] - c[1],
        points[3 * p + 2] - c[2] };
      // Depth in front of the camera, at least the sphere's radius.
      const double z = std::max(distance - vtkMath::Dot(q, d), radius + 1e-9 * distance);
      const double x = vtkMath::Dot(q, r) / z, y = vtkMath::Dot(q, u) / z, e = radius / z;
      x0 = std::min(x0, x - e);
      x1 = std::max(x1, x + e);
      y0 = std::min(y0, y - e);
      y1 = std::max(y1, y + e);
    }
    // In units of the window's half width and half height.
    x0 /= t * aspect;
    x1 /= t * aspect;
    y0 /= t;
    y1 /= t;
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    const double extent = std::max(0.5 * (x1 - x0), 0.5 * (y1 - y0));
    for (int a = 0; a < 3; ++a)
    {
      c[a] += distance * t * (cx * aspect * r[a] + cy * u[a]);
    }
    if (extent > 0.0)
    {
      distance *= extent / fill;
    }
  }
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + distance * d[0], c[1] + distance * d[1], c[2] + distance * d[2]);
  camera->SetViewUp(u);
  return true;
}

//------------------------------------------------------------------------------
bool CameraFraming::MainRange(const std::vector<int>& ijk, int lo[3], int hi[3])
{
  const size_t n = ijk.size() / 3;
  if (n == 0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    int last = 0;
    for (size_t b = 0; b < n; ++b)
    {
      last = std::max(last, ijk[3 * b + a]);
    }
    std::vector<size_t> slabs(static_cast<size_t>(last) + 1, 0);
    for (size_t b = 0; b < n; ++b)
    {
      ++slabs[std::max(ijk[3 * b + a], 0)];
    }
    // Runs of occupied slabs: [first, end) and their brick counts.
    struct Run
    {
      int First, Last;
      size_t Count;
    };
    std::vector<Run> runs;
    for (int k = 0; k <= last; ++k)
    {
      if (slabs[k] == 0)
      {
        continue;
      }
      if (runs.empty() || runs.back().Last != k - 1)
      {
        runs.push_back({ k, k, 0 });
      }
      runs.back().Last = k;
      runs.back().Count += slabs[k];
    }
    size_t kept = n, first = 0, end = runs.size();
    while (end - first > 1 && runs[first].Count < 0.01 * kept)
    {
      kept -= runs[first++].Count;
    }
    while (end - first > 1 && runs[end - 1].Count < 0.01 * kept)
    {
      kept -= runs[--end].Count;
    }
    lo[a] = runs[first].First;
    hi[a] = runs[end - 1].Last;
  }
  return true;
}

//------------------------------------------------------------------------------
bool CameraFraming::ImageBox(
  const unsigned char* rgb, int width, int height, double box[4], double full[4])
{
  if (!rgb || width <= 0 || height <= 0)
  {
    return false;
  }
  const size_t n = static_cast<size_t>(width) * height;
  std::vector<int> luminance(n);
  int brightest = 0;
  for (size_t p = 0; p < n; ++p)
  {
    luminance[p] = (299 * rgb[3 * p] + 587 * rgb[3 * p + 1] + 114 * rgb[3 * p + 2]) / 1000;
    brightest = std::max(brightest, luminance[p]);
  }
  if (brightest < 8)
  {
    return false;
  }
  const int threshold = std::max(brightest / 10, 4);
  std::vector<size_t> columns(width, 0), rows(height, 0);
  size_t total = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (luminance[static_cast<size_t>(y) * width + x] >= threshold)
      {
        ++columns[x];
        ++rows[y];
        ++total;
      }
    }
  }
  if (total < 4)
  {
    return false;
  }
  // The first and last index at which the cumulative count passes `cut`
  // (0: the first and last bright row or column).
  const auto span = [](const std::vector<size_t>& counts, double cut, int& first, int& last) {
    double sum = 0.0;
    first = 0;
    while (first + 1 < static_cast<int>(counts.size()) && (sum += counts[first]) <= cut)
    {
      ++first;
    }
    sum = 0.0;
    last = static_cast<int>(counts.size()) - 1;
    while (last > first && (sum += counts[last]) <= cut)
    {
      --last;
    }
  };
  // Those spans of the columns and rows, in window coordinates.
  const auto spans = [&](double cut, double out[4]) {
    int x0, x1, y0, y1;
    span(columns, cut, x0, x1);
    span(rows, cut, y0, y1);
    out[0] = 2.0 * x0 / width - 1.0;
    out[1] = 2.0 * (x1 + 1) / width - 1.0;
    out[2] = 2.0 * y0 / height - 1.0;
    out[3] = 2.0 * (y1 + 1) / height - 1.0;
  };
  spans(0.005 * total, box); // without the dimmest 0.5 % at either side
  if (full)
  {
    spans(0.0, full);
  }
  return true;
}

//------------------------------------------------------------------------------
bool CameraFraming::Refine(
  vtkCamera* camera, const double box[4], double aspect, double fill, const double full[4])
{
  if (!camera || !(box[1] > box[0]) || !(box[3] > box[2]) || !(aspect > 0.0) || !(fill > 0.0))
  {
    return false;
  }
  const double cx = 0.5 * (box[0] + box[1]), cy = 0.5 * (box[2] + box[3]);
  double needed = std::max(0.5 * (box[1] - box[0]), 0.5 * (box[3] - box[2])) / fill;
  if (full)
  {
    // Every bright pixel, about the new centre, within FullFill.
    const double reach =
      std::max(std::max(cx - full[0], full[1] - cx), std::max(cy - full[2], full[3] - cy));
    needed = std::max(needed, reach / FullFill);
  }
  const double scale = std::min(std::max(needed, 0.25), 4.0);
  if (std::abs(cx) < 0.02 && std::abs(cy) < 0.02 && std::abs(scale - 1.0) < 0.02)
  {
    return false;
  }
  double focal[3], position[3], d[3], u[3], r[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  camera->GetViewUp(u);
  for (int a = 0; a < 3; ++a)
  {
    d[a] = position[a] - focal[a];
  }
  const double distance = vtkMath::Normalize(d);
  const double along = vtkMath::Dot(u, d);
  for (int a = 0; a < 3; ++a)
  {
    u[a] -= along * d[a];
  }
  if (distance == 0.0 || vtkMath::Normalize(u) == 0.0)
  {
    return false;
  }
  const double forward[3] = { -d[0], -d[1], -d[2] };
  vtkMath::Cross(forward, u, r);
  const double t = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  for (int a = 0; a < 3; ++a)
  {
    focal[a] += distance * t * (cx * aspect * r[a] + cy * u[a]);
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(focal[0] + scale * distance * d[0], focal[1] + scale * distance * d[1],
    focal[2] + scale * distance * d[2]);
  camera->SetViewUp(u);
  return true;
}

} // namespace bvviewer
