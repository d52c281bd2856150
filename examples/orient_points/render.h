// SPDX-License-Identifier: GPL-3.0-or-later
// Picture of an oriented point set, as in the figures of the paper: each
// point is a small disc in its tangent plane, z-buffered, seen in an
// orthographic view. Points whose normal faces the eye are lit (Lambert) in a
// warm orange; points whose normal points away from the eye are black, so
// wrongly oriented regions of a closed surface show at a glance; points
// without a normal (0 0 0: unoriented) are grey discs facing the eye.
// Written as PNG with libpng.

#ifndef ORIENT_POINTS_RENDER_H
#define ORIENT_POINTS_RENDER_H

#include "options.h" // Error

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace orient_points {

typedef std::array<double, 3> Vec3;

struct Render_settings
{
  int width = 800;
  int height = 800;
  std::optional<Vec3> view; // from the points towards the eye; empty: automatic
  std::optional<Vec3> up;   // world direction shown upwards; empty: guessed_up()
};

struct Render_result
{
  Vec3 view, up; // the directions used
  std::size_t front_pixels = 0, back_pixels = 0, unoriented_pixels = 0, background_pixels = 0;
};

namespace internal {

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline Vec3 scaled(const Vec3& a, double s) { return {{a[0] * s, a[1] * s, a[2] * s}}; }
inline Vec3 plus(const Vec3& a, const Vec3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline Vec3 minus(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec3 normalized(const Vec3& a)
{
  const double l = std::sqrt(dot(a, a));
  return l > 0. ? scaled(a, 1. / l) : a;
}

/// A three-quarter view of the widest side: the horizontal direction (across
/// `up`) in which the points spread least, turned by 30 degrees about `up` and
/// raised by 20 degrees.
inline Vec3 automatic_view(const std::vector<Vec3>& points, const Vec3& centre, const Vec3& up)
{
  Vec3 a = std::abs(up[0]) < 0.9 ? Vec3{{1., 0., 0.}} : Vec3{{0., 0., 1.}};
  a = normalized(minus(a, scaled(up, dot(a, up))));
  const Vec3 b = cross(up, a);
  double saa = 0., sab = 0., sbb = 0.;
  for (const Vec3& p : points)
  {
    const Vec3 q = minus(p, centre);
    const double x = dot(q, a), y = dot(q, b);
    saa += x * x;
    sab += x * y;
    sbb += y * y;
  }
  // Eigenvector of the smaller eigenvalue of [[saa, sab], [sab, sbb]].
  const double half_trace = 0.5 * (saa + sbb);
  const double root = std::sqrt(std::max(0., 0.25 * (saa - sbb) * (saa - sbb) + sab * sab));
  const double lambda = half_trace - root;
  double x = sab, y = lambda - saa;
  if (std::abs(x) + std::abs(y) < 1e-12 * (std::abs(saa) + std::abs(sbb) + 1e-300))
  {
    x = lambda - sbb;
    y = sab;
  }
  if (std::abs(x) + std::abs(y) == 0.)
  {
    x = 0.;
    y = 1.;
  }
  Vec3 w = normalized(plus(scaled(a, x), scaled(b, y)));
  // Deterministic side: the largest component positive.
  std::size_t largest = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(w[i]) > std::abs(w[largest]))
      largest = i;
  if (w[largest] < 0.)
    w = scaled(w, -1.);
  const double azimuth = 30. * M_PI / 180., elevation = 20. * M_PI / 180.;
  const Vec3 side = cross(up, w);
  const Vec3 horizontal = plus(scaled(w, std::cos(azimuth)), scaled(side, std::sin(azimuth)));
  return normalized(plus(scaled(horizontal, std::cos(elevation)), scaled(up, std::sin(elevation))));
}

/// The up direction when none is given: +z for a set that spreads in z less
/// than half as far as in x and in y (a terrain or a city, which scanners
/// record with z up), +y otherwise (the convention of most mesh files).
inline Vec3 guessed_up(const Vec3& lo, const Vec3& hi)
{
  const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  return dz < 0.5 * dx && dz < 0.5 * dy ? Vec3{{0., 0., 1.}} : Vec3{{0., 1., 0.}};
}

inline void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb)
{
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(width);
  image.height = png_uint_32(height);
  image.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&image, path.c_str(), 0, rgb.data(), 0, nullptr))
  {
    const std::string message = image.message;
    png_image_free(&image);
    throw Error("cannot write PICTURE: libpng: " + message);
  }
  png_image_free(&image);
}

} // namespace internal

/// Splat radius of each point: 0.8 times the distance to its 6th nearest
/// neighbour, so that discs close the gaps of uneven samplings too.
inline std::vector<double> splat_radii(const std::vector<Vec3>& points)
{
  typedef CGAL::Search_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  std::vector<Traits::Point_d> cgal_points;
  cgal_points.reserve(points.size());
  for (const Vec3& p : points)
    cgal_points.emplace_back(p[0], p[1], p[2]);
  Search::Tree tree(cgal_points.begin(), cgal_points.end());
  tree.build();
  std::vector<double> radii(points.size(), 0.);
  const unsigned k = 7; // the point itself and 6 neighbours
  for (std::size_t i = 0; i < cgal_points.size(); ++i)
  {
    Search search(tree, cgal_points[i], k);
    double farthest = 0.;
    for (const auto& neighbour : search)
      farthest = std::max(farthest, neighbour.second);
    radii[i] = 0.8 * std::sqrt(farthest);
  }
  return radii;
}

/// Renders `points` with unit `normals` (or 0 0 0: unoriented, drawn grey) as
/// discs of the given `radii` (in the points' units) to the PNG file `path`.
inline Render_result render_points(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                   const std::vector<double>& radii, const Render_settings& settings,
                                   const std::string& path)
{
  using namespace internal;
  Render_result result;
  const int ss = std::size_t(settings.width) * std::size_t(settings.height) <= 4000000u ? 2 : 1;
  const int W = settings.width * ss, H = settings.height * ss;

  // Camera frame: e towards the eye, r to the right, t upwards on the screen.
  Vec3 lo{
    {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}};
  Vec3 hi = scaled(lo, -1.);
  for (const Vec3& p : points)
    for (int i = 0; i < 3; ++i)
    {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  const Vec3 centre = points.empty() ? Vec3{{0., 0., 0.}} : scaled(plus(lo, hi), 0.5);
  Vec3 up = normalized(settings.up ? *settings.up : guessed_up(lo, hi));
  const Vec3 e = settings.view ? normalized(*settings.view) : automatic_view(points, centre, up);
  if (std::abs(dot(e, up)) > 0.99) // looking along `up`: another up
    up = std::abs(e[2]) < 0.9 ? Vec3{{0., 0., 1.}} : Vec3{{1., 0., 0.}};
  const Vec3 r = normalized(cross(up, e));
  const Vec3 t = cross(e, r);
  result.view = e;
  result.up = up;
  const Vec3 light = normalized(plus(plus(scaled(e, 0.9), scaled(t, 0.35)), scaled(r, -0.25)));

  // Screen scale: the projected points fill 90 % of the picture.
  double umin = std::numeric_limits<double>::max(), umax = -umin, vmin = umin, vmax = -umin;
  for (const Vec3& p : points)
  {
    const Vec3 q = minus(p, centre);
    umin = std::min(umin, dot(q, r));
    umax = std::max(umax, dot(q, r));
    vmin = std::min(vmin, dot(q, t));
    vmax = std::max(vmax, dot(q, t));
  }
  if (points.empty())
    umin = umax = vmin = vmax = 0.;
  double largest_radius = 0.;
  for (double r : radii)
    largest_radius = std::max(largest_radius, r);
  const double du = umax - umin + 2 * largest_radius, dv = vmax - vmin + 2 * largest_radius;
  const double scale =
    (du > 0. || dv > 0.) ? std::min(du > 0. ? 0.9 * W / du : 1e300, dv > 0. ? 0.9 * H / dv : 1e300) : 1.;
  const double uc = 0.5 * (umin + umax), vc = 0.5 * (vmin + vmax);

  const float nothing = -std::numeric_limits<float>::infinity();
  std::vector<float> depth(std::size_t(W) * H, nothing);
  std::vector<float> colour(std::size_t(W) * H * 3, 1.f); // white background
  const Vec3 warm{{0.96, 0.58, 0.22}};
  const float grey = 0.6f;

  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Vec3 q = minus(points[i], centre);
    const bool unoriented = normals[i][0] == 0. && normals[i][1] == 0. && normals[i][2] == 0.;
    const Vec3& n = unoriented ? e : normals[i];
    const double ne = dot(n, e), nr = dot(n, r), nt = dot(n, t);
    const double px = 0.5 * W + (dot(q, r) - uc) * scale;
    const double py = 0.5 * H - (dot(q, t) - vc) * scale;
    const double d = dot(q, e);
    // At least a pixel wide.
    // An unoriented point's disc faces the eye, at half the radius not to hide the tangent discs.
    const double world_radius = std::max(unoriented ? 0.5 * radii[i] : radii[i], 0.75 * ss / scale);
    const double rp = world_radius * scale;
    Vec3 c{{0., 0., 0.}};
    if (unoriented)
      c = Vec3{{grey, grey, grey}};
    else if (ne > 0.)
      c = scaled(warm, 0.22 + 0.78 * std::max(0., dot(n, light)));
    // Tangent-plane disc: a pixel offset (a, b) along (r, t) lies at depth
    // offset z with nr a + nt b + ne z = 0, inside when a^2 + b^2 + z^2 <= R^2.
    const double ne_c = ne >= 0. ? std::max(ne, 0.15) : std::min(ne, -0.15);
    const int x0 = std::max(0, int(std::floor(px - rp))), x1 = std::min(W - 1, int(std::ceil(px + rp)));
    const int y0 = std::max(0, int(std::floor(py - rp))), y1 = std::min(H - 1, int(std::ceil(py + rp)));
    const double R2 = world_radius * world_radius;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
      {
        const double a = (x + 0.5 - px) / scale, b = -(y + 0.5 - py) / scale;
        const double z = -(nr * a + nt * b) / ne_c;
        if (a * a + b * b + z * z > R2)
          continue;
        const std::size_t k = std::size_t(y) * W + x;
        const float zd = float(d + z);
        if (zd > depth[k])
        {
          depth[k] = zd;
          for (int j = 0; j < 3; ++j)
            colour[3 * k + j] = float(c[j]);
        }
      }
  }

  // Down-sample (ss x ss box filter) to 8-bit RGB.
  std::vector<std::uint8_t> rgb(std::size_t(settings.width) * settings.height * 3);
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x)
    {
      float sum[3] = {0.f, 0.f, 0.f};
      for (int sy = 0; sy < ss; ++sy)
        for (int sx = 0; sx < ss; ++sx)
        {
          const std::size_t k = std::size_t(y * ss + sy) * W + (x * ss + sx);
          for (int j = 0; j < 3; ++j)
            sum[j] += colour[3 * k + j];
        }
      const std::size_t o = (std::size_t(y) * settings.width + x) * 3;
      for (int j = 0; j < 3; ++j)
        rgb[o + j] = std::uint8_t(std::lround(std::clamp(sum[j] / (ss * ss), 0.f, 1.f) * 255.f));
    }
  for (std::size_t k = 0; k < depth.size(); ++k)
  {
    if (depth[k] == nothing)
      ++result.background_pixels;
    else if (colour[3 * k] == 0.f && colour[3 * k + 1] == 0.f && colour[3 * k + 2] == 0.f)
      ++result.back_pixels;
    else if (colour[3 * k] == grey && colour[3 * k + 1] == grey && colour[3 * k + 2] == grey)
      ++result.unoriented_pixels;
    else
      ++result.front_pixels;
  }
  internal::write_png(path, settings.width, settings.height, rgb);
  return result;
}

/// What the render stage's summary line says of a picture of `width` x `height`.
inline std::string render_summary(const Render_result& r, int width, int height)
{
  char text[320];
  const double covered = std::max<double>(1., double(r.front_pixels + r.back_pixels + r.unoriented_pixels));
  std::snprintf(text, sizeof(text),
                "%dx%d, view %.3g,%.3g,%.3g, up %.3g,%.3g,%.3g; of the pixels drawn, %.1f %% show a normal "
                "towards the eye, %.1f %% away from it, %.1f %% an unoriented point",
                width, height, r.view[0], r.view[1], r.view[2], r.up[0], r.up[1], r.up[2],
                100. * double(r.front_pixels) / covered, 100. * double(r.back_pixels) / covered,
                100. * double(r.unoriented_pixels) / covered);
  return text;
}

} // namespace orient_points

#endif // ORIENT_POINTS_RENDER_H
