// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: arbitrary bytes as an INPUT file of orient_points (the first
// byte picks the extension: '0' .xyz, '1' .pwn, '2' .ply, '3' .off, others
// modulo 4), read by the tool's own read_input(), then oriented by
// CGAL::orient_by_contraction_visibility().
//
// A file the tool rejects with its one-line error (orient_points::Error, a
// CGAL precondition of the reader, out of memory while reading) is a correct
// outcome. A bug is: anything thrown by the orienter, a crash, a hang, a
// sanitizer report, or a broken return contract, checked below (abort()).
//
// Built as a libFuzzer binary by clang (-DORIENT_FUZZ=ON), and with
// replay_main.cpp by any compiler as fuzz_replay, which runs the seed corpus
// and the regression inputs (crashes the fuzzer found) in ctest.

#include "orient_points/read_input.h"

#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <new>
#include <string>

#include <unistd.h>

namespace {

namespace op = orient_points;

void contract_broken(const char* what)
{
  std::fprintf(stderr, "fuzz_orient_points_input: return contract broken: %s\n", what);
  std::abort();
}

bool orientable(const op::Entry& e)
{
  const op::Point& p = std::get<0>(e);
  const op::Vector& n = std::get<1>(e);
  return op::internal::finite(p) && std::isfinite(n.x()) && std::isfinite(n.y()) && std::isfinite(n.z()) &&
         (n.x() != 0. || n.y() != 0. || n.z() != 0.);
}

/// Orients `points` and checks the documented outcome against `before`.
void orient_and_check(std::vector<op::Entry>& points, std::size_t neighbors, double normal_offset)
{
  const std::vector<op::Entry> before = points;
  const auto first_unoriented =
    CGAL::orient_by_contraction_visibility(points, CGAL::parameters::number_of_neighbors(neighbors)
                                                     .normal_offset(normal_offset)
                                                     .point_map(CGAL::Nth_of_tuple_property_map<0, op::Entry>())
                                                     .normal_map(CGAL::Nth_of_tuple_property_map<1, op::Entry>()));
  const std::size_t oriented = std::size_t(first_unoriented - points.begin());
  std::size_t orientable_count = 0;
  for (const op::Entry& e : before)
    orientable_count += orientable(e);
  if (oriented != orientable_count && !(orientable_count == 0 && oriented == 0))
    contract_broken("not every orientable point was oriented");
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const op::Entry& e = points[i];
    if (i > 0 && (i < oriented) == (i - 1 < oriented) && std::get<2>(e) <= std::get<2>(points[i - 1]))
      contract_broken("the order of the points changed within a part");
    // `before` is in INPUT order, indices increasing (non-finite points are not in it).
    const auto input =
      std::lower_bound(before.begin(), before.end(), std::get<2>(e),
                       [](const op::Entry& b, std::size_t index) { return std::get<2>(b) < index; });
    if (input == before.end() || std::get<2>(*input) != std::get<2>(e))
      contract_broken("a point that was not in the input");
    const op::Vector& in = std::get<1>(*input);
    const op::Vector& out = std::get<1>(e);
    if (i >= oriented)
    {
      if (orientable(e))
        contract_broken("an orientable point was left unoriented");
      if (!(in == out) && !(std::isnan(in.x()) || std::isnan(in.y()) || std::isnan(in.z())))
        contract_broken("an unoriented point's normal changed");
      continue;
    }
    if (!(std::abs(out.squared_length() - 1.) < 1e-9))
      contract_broken("an oriented normal is not of unit length");
    // The sign is all that changes: out is parallel to in.
    const double largest = (std::max)({std::abs(in.x()), std::abs(in.y()), std::abs(in.z())});
    const op::Vector scaled = in / largest;
    if (!(std::abs(out * scaled) / std::sqrt(scaled.squared_length()) > 1. - 1e-6))
    {
      std::fprintf(stderr, "point %zu: input normal %.17g %.17g %.17g, output %.17g %.17g %.17g\n", std::get<2>(e),
                   in.x(), in.y(), in.z(), out.x(), out.y(), out.z());
      contract_broken("an oriented normal is not the input normal or its opposite");
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
    return 0;
  static const char* const extensions[] = {"xyz", "pwn", "ply", "off"};
  const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                           "/fuzz_orient_points_input_" + std::to_string(::getpid()) + "." + extensions[data[0] % 4];
  {
    std::ofstream file(path, std::ios::binary);
    file.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  op::Input_points input;
  std::ostringstream chatter; // CGAL's messages, as in the tool
  std::streambuf* cerr_buffer = std::cerr.rdbuf(chatter.rdbuf());
  bool read = false;
  try
  {
    op::check_input_file(path);
    input = op::read_input(path, chatter);
    read = true;
  }
  catch (const op::Error&)
  {}
  catch (const CGAL::Failure_exception&)
  {}
  catch (const std::bad_alloc&)
  {}
  std::cerr.rdbuf(cerr_buffer);
  std::remove(path.c_str());
  if (!read)
    return 0;
  // Without normals in the file, the points get +-z, as unoriented as can be.
  if (!input.has_normals)
    for (op::Entry& e : input.finite)
      std::get<1>(e) = op::Vector(0, 0, std::get<2>(e) % 2 ? 1. : -1.);
  // The first byte also picks the neighbours and the contraction or the ends of the normals.
  orient_and_check(input.finite, 1 + data[0] / 4 % 16, data[0] & 64 ? 0.25 : 0.);
  return 0;
}
