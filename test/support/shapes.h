// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic shapes sampled with their true outward normals, for tests:
// spheres, tori, an open hemisphere, a thin plate (two close sheets) and a
// wavy open sheet.

#ifndef ORIENT_TEST_SUPPORT_SHAPES_H
#define ORIENT_TEST_SUPPORT_SHAPES_H

#include "ground_truth.h"

#include <cmath>
#include <random>
#include <vector>

namespace shapes {

using ground_truth::Point_3;
using ground_truth::Sample;
using ground_truth::Vector_3;

/// Uniform random unit vector.
inline Vector_3 random_direction(std::mt19937& random)
{
  std::normal_distribution<double> gauss;
  for (;;)
  {
    const Vector_3 v(gauss(random), gauss(random), gauss(random));
    const double length = std::sqrt(v.squared_length());
    if (length > 1e-9)
      return v / length;
  }
}

/// n points on the sphere (center, radius); with `upper_half_only`, the open
/// hemisphere z >= center.z.
inline Sample sphere(std::size_t n, const Point_3& center, double radius, unsigned seed,
                     bool upper_half_only = false)
{
  std::mt19937 random(seed);
  Sample s;
  while (s.points.size() < n)
  {
    Vector_3 d = random_direction(random);
    if (upper_half_only && d.z() < 0.)
      d = Vector_3(d.x(), d.y(), -d.z());
    s.points.push_back(center + radius * d);
    s.true_normals.push_back(d);
  }
  return s;
}

/// n points on the torus around the z axis through `center`, radii R > r, area-uniform.
inline Sample torus(std::size_t n, const Point_3& center, double R, double r, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> angle(0., 2. * M_PI), unit(0., 1.);
  Sample s;
  while (s.points.size() < n)
  {
    const double u = angle(random), v = angle(random);
    // Rejection keeps the density uniform by area (the outer side is larger).
    if (unit(random) * (R + r) > R + r * std::cos(v))
      continue;
    const Vector_3 normal(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    const Vector_3 ring(std::cos(u), std::sin(u), 0.);
    s.points.push_back(center + R * ring + r * normal);
    s.true_normals.push_back(normal);
  }
  return s;
}

/// n points on the closed box [-1,1] x [-1,1] x [-t/2, t/2], area-uniform: a
/// thin plate whose two large faces are close sheets when t is small.
inline Sample plate(std::size_t n, double thickness, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1., 1.);
  const double h = thickness / 2.;
  // Areas: the two large faces, then the four thin sides.
  const double big = 4., side = 2. * thickness;
  std::discrete_distribution<int> face({big, big, side, side, side, side});
  Sample s;
  while (s.points.size() < n)
  {
    const int f = face(random);
    const double a = unit(random), b = unit(random);
    switch (f)
    {
    case 0:
      s.points.emplace_back(a, b, h);
      s.true_normals.emplace_back(0, 0, 1);
      break;
    case 1:
      s.points.emplace_back(a, b, -h);
      s.true_normals.emplace_back(0, 0, -1);
      break;
    case 2:
      s.points.emplace_back(1, a, b * h);
      s.true_normals.emplace_back(1, 0, 0);
      break;
    case 3:
      s.points.emplace_back(-1, a, b * h);
      s.true_normals.emplace_back(-1, 0, 0);
      break;
    case 4:
      s.points.emplace_back(a, 1, b * h);
      s.true_normals.emplace_back(0, 1, 0);
      break;
    default:
      s.points.emplace_back(a, -1, b * h);
      s.true_normals.emplace_back(0, -1, 0);
      break;
    }
  }
  return s;
}

/// n points on the open sheet z = a sin(3x) cos(3y) over [-1,1]^2, normals
/// up, each point moved by `noise` (a length) along a random direction.
inline Sample wavy_sheet(std::size_t n, double amplitude, double noise, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1., 1.);
  Sample s;
  while (s.points.size() < n)
  {
    const double x = unit(random), y = unit(random);
    const double dzdx = 3. * amplitude * std::cos(3. * x) * std::cos(3. * y);
    const double dzdy = -3. * amplitude * std::sin(3. * x) * std::sin(3. * y);
    const Vector_3 up(-dzdx, -dzdy, 1.);
    s.points.push_back(Point_3(x, y, amplitude * std::sin(3. * x) * std::cos(3. * y)) +
                       noise * random_direction(random));
    s.true_normals.push_back(up / std::sqrt(up.squared_length()));
  }
  return s;
}

/// Targets of a smoothing: where x > 0 the true normal with weight 4,
/// elsewhere the wrong one with weight 0, which the smoothing should fill.
struct Half_confident
{
  std::vector<Vector_3> target;
  std::vector<double> weights;
};

inline Half_confident half_confident(const Sample& s)
{
  Half_confident h;
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    const bool confident = s.points[i].x() > 0.;
    h.target.push_back(confident ? s.true_normals[i] : -s.true_normals[i]);
    h.weights.push_back(confident ? 4. : 0.);
  }
  return h;
}

/// Concatenation of two samples.
inline Sample join(Sample a, const Sample& b)
{
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  a.true_normals.insert(a.true_normals.end(), b.true_normals.begin(), b.true_normals.end());
  return a;
}

} // namespace shapes

#endif
