// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper of the orient_points tool: writes points sampled uniformly on a
// sphere, in random order, as a point file (.xyz, .pwn, .ply, .off: by
// extension, coordinates with 17 digits or binary PLY).
//
//   orient_points_make_sphere OUT N [--normals none|outward|inward|random]
//                             [--zero-normal-every M] [--nan-every M]
//                             [--seed S] [--ascii] [--colours] [--label]
//                             [--hemisphere] [--noise F]
//
// The sphere has centre (0.3, -0.2, 0.5) and radius 1.5, so the tool's
// normalization is exercised. --zero-normal-every M gives every M-th point
// the normal 0 0 0 (unorientable); --nan-every M gives every M-th point NaN
// coordinates. Points 0, M, 2M... counting from M-1. --colours adds the
// colours red, green, blue (uchar PLY properties; in a text file three
// columns after x y z), --label an int label (a PLY property; in a text file
// one column), both from the point's index. --hemisphere samples only the
// half above the centre (z > 0.5): an open surface. --noise F moves each
// point along its radius by up to F times the radius, either way.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Random.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " OUT N [--normals none|outward|inward|random] "
              << "[--zero-normal-every M] [--nan-every M] [--seed S] [--ascii] [--colours] [--label] [--hemisphere] "
              << "[--noise F]\n";
    return 2;
  }
  const std::string out = argv[1];
  const long count = std::atol(argv[2]);
  std::string normals = "none";
  long zero_every = 0, nan_every = 0;
  double noise = 0.;
  unsigned seed = 7;
  bool ascii = false, colours = false, label = false, hemisphere = false;
  for (int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--normals" && i + 1 < argc)
      normals = argv[++i];
    else if (a == "--zero-normal-every" && i + 1 < argc)
      zero_every = std::atol(argv[++i]);
    else if (a == "--nan-every" && i + 1 < argc)
      nan_every = std::atol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = unsigned(std::atol(argv[++i]));
    else if (a == "--ascii")
      ascii = true;
    else if (a == "--colours")
      colours = true;
    else if (a == "--label")
      label = true;
    else if (a == "--hemisphere")
      hemisphere = true;
    else if (a == "--noise" && i + 1 < argc)
      noise = std::atof(argv[++i]);
    else
    {
      std::cerr << "make_sphere: unknown argument " << a << "\n";
      return 2;
    }
  }
  if (count < 1 || (normals != "none" && normals != "outward" && normals != "inward" && normals != "random"))
  {
    std::cerr << "make_sphere: bad arguments\n";
    return 2;
  }

  CGAL::Random random(seed);
  const Vector centre(0.3, -0.2, 0.5);
  const double radius = 1.5;
  CGAL::Point_set_3<Point, Vector> points;
  if (normals != "none")
    points.add_normal_map();
  CGAL::Point_set_3<Point, Vector>::Property_map<unsigned char> rgb[3];
  if (colours)
    for (int c = 0; c < 3; ++c)
      rgb[c] = points.add_property_map<unsigned char>(c == 0 ? "red" : c == 1 ? "green" : "blue", 0).first;
  CGAL::Point_set_3<Point, Vector>::Property_map<int> labels;
  if (label)
    labels = points.add_property_map<int>("label", 0).first;
  for (long i = 0; i < count; ++i)
  {
    // Uniform on the sphere: z uniform in [-1, 1], angle uniform.
    const double z = random.get_double(hemisphere ? 0. : -1., 1.), phi = random.get_double(0., 2. * M_PI);
    const double s = std::sqrt(std::max(0., 1. - z * z));
    const Vector u(s * std::cos(phi), s * std::sin(phi), z);
    Point p = CGAL::ORIGIN + centre + radius * (1. + (noise > 0. ? random.get_double(-noise, noise) : 0.)) * u;
    if (nan_every > 0 && (i + 1) % nan_every == 0)
    {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      p = Point(nan, nan, nan);
    }
    auto it = points.insert(p);
    if (colours)
    {
      rgb[0][*it] = (unsigned char)(i % 256);
      rgb[1][*it] = (unsigned char)(i * 7 % 256);
      rgb[2][*it] = 200; // never a unit normal
    }
    if (label)
      labels[*it] = int(i);
    if (normals != "none")
    {
      double sign = normals == "outward" ? 1. : normals == "inward" ? -1. : (random.get_bool() ? 1. : -1.);
      Vector n = sign * u;
      if (zero_every > 0 && (i + 1) % zero_every == 0)
        n = CGAL::NULL_VECTOR;
      points.normal(*it) = n;
    }
  }

  std::ofstream os(out, std::ios::binary);
  bool ok = bool(os);
  const std::string ext = out.substr(out.find_last_of('.') + 1);
  if (ok)
  {
    if (ext == "ply")
    {
      if (ascii)
        CGAL::IO::set_ascii_mode(os);
      else
        CGAL::IO::set_binary_mode(os);
      ok = CGAL::IO::write_PLY(os, points, CGAL::parameters::stream_precision(17));
    }
    else if (ext == "off")
      ok = CGAL::IO::write_OFF(os, points, CGAL::parameters::stream_precision(17));
    else
    {
      // By hand: CGAL 5.5's write_XYZ(Point_set_3) crashes without normals.
      os.precision(17);
      for (auto it = points.begin(); it != points.end(); ++it)
      {
        os << points.point(*it);
        if (points.has_normal_map())
          os << ' ' << points.normal(*it);
        if (colours)
          os << ' ' << int(rgb[0][*it]) << ' ' << int(rgb[1][*it]) << ' ' << int(rgb[2][*it]);
        if (label)
          os << ' ' << labels[*it];
        os << '\n';
      }
    }
  }
  if (!ok || !os)
  {
    std::cerr << "make_sphere: cannot write " << out << "\n";
    return 1;
  }
  return 0;
}
