/**
 * @file    vtkBrickRayWalk.h
 * @brief   The census's rays and their walk through a brick grid (private to
 *          vtkBrickVisibilityCensus and vtkBrickRayTermination, which must
 *          trace the very same rays).
 *
 * For each of vtkBrickVisibilityCensus's directions, RaysPerDirection^2
 * parallel rays, stratified (with a fixed jitter) over the bounding
 * rectangle of the volume's silhouette; each is clipped to the volume
 * ([0, cells] per axis, index space) and walked through the bricks it
 * crosses (Amanatides and Woo). The ray parameter t is a length in cells
 * from the volume's centre (negative before it).
 */
#ifndef vtkBrickRayWalk_h
#define vtkBrickRayWalk_h

#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkBrickRayWalk
{
// A fixed, well-spread jitter in [0, 1) for stratified ray positions.
inline double Jitter(int a, int b, int salt)
{
  unsigned int h = static_cast<unsigned int>(a) * 73856093u ^ static_cast<unsigned int>(b) * 19349663u ^
    static_cast<unsigned int>(salt) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffffu) / static_cast<double>(0x1000000);
}

/**
 * Narrow [t0, t1] to where o + t u lies inside the box [low, high] (slabs);
 * true if some of it is left.
 */
inline bool ClipToBox(
  const double o[3], const double u[3], const double low[3], const double high[3], double& t0, double& t1)
{
  for (int k = 0; k < 3 && t0 < t1; ++k)
  {
    if (std::abs(u[k]) < 1e-12)
    {
      if (o[k] < low[k] || o[k] > high[k])
      {
        t1 = t0;
      }
      continue;
    }
    double ta = (low[k] - o[k]) / u[k], tb = (high[k] - o[k]) / u[k];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0;
}

/**
 * The rays of one direction `u` (unit, index space) across a volume of
 * `size` cells per axis.
 */
struct Rays
{
  double U[3];
  double E1[3], E2[3]; // an orthonormal basis of the plane across the rays
  double Centre[3];
  double Lo[2], Hi[2]; // the silhouette's bounding rectangle in that plane
  double Size[3];
  int Salt = 0;

  Rays(const double u[3], const double size[3], int salt)
  {
    std::copy(u, u + 3, this->U);
    std::copy(size, size + 3, this->Size);
    this->Salt = salt;
    const double pick[3] = { std::abs(u[0]) < 0.9 ? 1.0 : 0.0, std::abs(u[0]) < 0.9 ? 0.0 : 1.0, 0.0 };
    double* e1 = this->E1;
    double* e2 = this->E2;
    e1[0] = pick[1] * u[2] - pick[2] * u[1];
    e1[1] = pick[2] * u[0] - pick[0] * u[2];
    e1[2] = pick[0] * u[1] - pick[1] * u[0];
    const double n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (int k = 0; k < 3; ++k)
    {
      e1[k] /= n1;
    }
    e2[0] = u[1] * e1[2] - u[2] * e1[1];
    e2[1] = u[2] * e1[0] - u[0] * e1[2];
    e2[2] = u[0] * e1[1] - u[1] * e1[0];
    for (int k = 0; k < 3; ++k)
    {
      this->Centre[k] = 0.5 * size[k];
    }
    this->Lo[0] = this->Lo[1] = std::numeric_limits<double>::max();
    this->Hi[0] = this->Hi[1] = -std::numeric_limits<double>::max();
    for (int corner = 0; corner < 8; ++corner)
    {
      double p[3];
      for (int a = 0; a < 3; ++a)
      {
        p[a] = ((corner >> a) & 1 ? size[a] : 0.0) - this->Centre[a];
      }
      const double q[2] = { p[0] * e1[0] + p[1] * e1[1] + p[2] * e1[2],
        p[0] * e2[0] + p[1] * e2[1] + p[2] * e2[2] };
      for (int k = 0; k < 2; ++k)
      {
        this->Lo[k] = std::min(this->Lo[k], q[k]);
        this->Hi[k] = std::max(this->Hi[k], q[k]);
      }
    }
  }

  /**
   * The area each of n x n rays stands for.
   */
  double Area(int n) const { return (this->Hi[0] - this->Lo[0]) * (this->Hi[1] - this->Lo[1]) / (n * n); }

  /**
   * Ray (rx, ry) of n x n: its origin, and the part [t0, t1] inside the
   * volume; false if it misses the volume.
   */
  bool Get(int rx, int ry, int n, double o[3], double& t0, double& t1) const
  {
    const double a = this->Lo[0] + (rx + Jitter(rx, ry, 2 * this->Salt)) / n * (this->Hi[0] - this->Lo[0]);
    const double b =
      this->Lo[1] + (ry + Jitter(rx, ry, 2 * this->Salt + 1)) / n * (this->Hi[1] - this->Lo[1]);
    for (int k = 0; k < 3; ++k)
    {
      o[k] = this->Centre[k] + a * this->E1[k] + b * this->E2[k];
    }
    t0 = -std::numeric_limits<double>::max();
    t1 = std::numeric_limits<double>::max();
    const double origin[3] = { 0.0, 0.0, 0.0 };
    return ClipToBox(o, this->U, origin, this->Size, t0, t1);
  }
};

/**
 * Walk o + t u over [t0, t1] through bricks of `s` cells on `grid`, calling
 * visit(cell, brick index, t in, t out) for each brick crossed (in order);
 * visit returns false to stop.
 */
template <class Visit>
void Walk(const double o[3], const double u[3], double t0, double t1, double s, const int grid[3],
  Visit&& visit)
{
  int cell[3], step[3];
  double next[3], delta[3];
  for (int k = 0; k < 3; ++k)
  {
    const double p = o[k] + (t0 + 1e-9) * u[k];
    cell[k] = std::min(std::max(static_cast<int>(std::floor(p / s)), 0), grid[k] - 1);
    if (std::abs(u[k]) < 1e-12)
    {
      step[k] = 0;
      next[k] = delta[k] = std::numeric_limits<double>::max();
    }
    else
    {
      step[k] = u[k] > 0 ? 1 : -1;
      const double boundary = (cell[k] + (u[k] > 0 ? 1 : 0)) * s;
      next[k] = (boundary - o[k]) / u[k];
      delta[k] = s / std::abs(u[k]);
    }
  }
  double t = t0;
  while (t < t1)
  {
    const int axis = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
    const double tn = std::min(next[axis], t1);
    const vtkIdType brick = (static_cast<vtkIdType>(cell[2]) * grid[1] + cell[1]) * grid[0] + cell[0];
    if (tn - t > 1e-9 && !visit(cell, brick, t, tn))
    {
      return;
    }
    t = tn;
    cell[axis] += step[axis];
    next[axis] += delta[axis];
    if (cell[axis] < 0 || cell[axis] >= grid[axis])
    {
      return;
    }
  }
}
}

#endif
