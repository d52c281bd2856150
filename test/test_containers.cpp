// SPDX-License-Identifier: GPL-3.0-or-later
// The orienter on any point container with any kernel: std::vector of
// std::pair, of std::tuple, of CGAL::Point_with_normal_3, std::deque,
// std::list and CGAL::Point_set_3, with Simple_cartesian<double>, Epick and
// Simple_cartesian<float>. The same data gives the same result in every
// container: the same normals bit for bit, the same unorientable points packed
// at the end in the same order.

#include "shapes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_with_normal_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <deque>
#include <iterator>
#include <limits>
#include <list>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<double> Cartesian_double;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Simple_cartesian<float> Cartesian_float;

/// What a container holds after the call, in container order, as doubles,
/// and how many points were reported unoriented.
struct Outcome
{
  std::vector<std::array<double, 6> > entries;
  std::size_t unoriented = 0;
};

template <typename Point, typename Vector>
std::array<double, 6> entry(const Point& p, const Vector& n)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()), CGAL::to_double(n.x()),
           CGAL::to_double(n.y()), CGAL::to_double(n.z())}};
}

/// A sphere with PCA normals of random signs; three points cannot be
/// oriented (a zero normal, a non-finite normal, a non-finite point).
template <typename K>
struct Data
{
  std::vector<typename K::Point_3> points;
  std::vector<typename K::Vector_3> normals;
  std::vector<ground_truth::Vector_3> true_normals;
};

template <typename K>
Data<K> make_data()
{
  const shapes::Sample s = shapes::sphere(3000, ground_truth::Point_3(0.5, -1, 2), 3., 11);
  std::vector<ground_truth::Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  std::mt19937 random(5);
  for (ground_truth::Vector_3& n : normals)
    if (random() % 2)
      n = -n;
  Data<K> d;
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    const ground_truth::Point_3& p = s.points[i];
    const ground_truth::Vector_3& n = normals[i];
    typedef typename K::FT FT;
    d.points.emplace_back(FT(p.x()), FT(p.y()), FT(p.z()));
    d.normals.emplace_back(FT(n.x()), FT(n.y()), FT(n.z()));
  }
  d.true_normals = s.true_normals;
  const typename K::FT not_a_number = std::numeric_limits<typename K::FT>::quiet_NaN();
  d.normals[17] = typename K::Vector_3(0, 0, 0);
  d.normals[1234] = typename K::Vector_3(not_a_number, 0, 1);
  d.points[2999] = typename K::Point_3(0, not_a_number, 0);
  return d;
}

constexpr std::size_t unorientable_count = 3;

/// Containers of a point and a normal with their property maps.
template <typename Range, typename PointMap, typename NormalMap, typename Make>
Outcome run_range(Range points, PointMap point_map, NormalMap normal_map, Make /* make element */)
{
  const auto first_unoriented =
    CGAL::orient_by_contraction_visibility(points, CGAL::parameters::point_map(point_map).normal_map(normal_map));
  Outcome o;
  o.unoriented = std::size_t(std::distance(first_unoriented, points.end()));
  for (const auto& element : points)
    o.entries.push_back(entry(get(point_map, element), get(normal_map, element)));
  return o;
}

template <typename Container, typename K>
Container pairs(const Data<K>& d)
{
  Container c;
  for (std::size_t i = 0; i < d.points.size(); ++i)
    c.push_back(std::make_pair(d.points[i], d.normals[i]));
  return c;
}

template <typename K>
Outcome vector_of_pairs(const Data<K>& d)
{
  typedef std::pair<typename K::Point_3, typename K::Vector_3> Pwn;
  return run_range(pairs<std::vector<Pwn> >(d), CGAL::First_of_pair_property_map<Pwn>(),
                   CGAL::Second_of_pair_property_map<Pwn>(), 0);
}

template <typename K>
Outcome deque_of_pairs(const Data<K>& d)
{
  typedef std::pair<typename K::Point_3, typename K::Vector_3> Pwn;
  return run_range(pairs<std::deque<Pwn> >(d), CGAL::First_of_pair_property_map<Pwn>(),
                   CGAL::Second_of_pair_property_map<Pwn>(), 0);
}

template <typename K>
Outcome list_of_pairs(const Data<K>& d)
{
  typedef std::pair<typename K::Point_3, typename K::Vector_3> Pwn;
  return run_range(pairs<std::list<Pwn> >(d), CGAL::First_of_pair_property_map<Pwn>(),
                   CGAL::Second_of_pair_property_map<Pwn>(), 0);
}

template <typename K>
Outcome vector_of_tuples(const Data<K>& d)
{
  // The normal first, then an index, then the point: any layout works.
  typedef std::tuple<typename K::Vector_3, std::size_t, typename K::Point_3> Entry;
  std::vector<Entry> c;
  for (std::size_t i = 0; i < d.points.size(); ++i)
    c.emplace_back(d.normals[i], i, d.points[i]);
  return run_range(c, CGAL::Nth_of_tuple_property_map<2, Entry>(), CGAL::Nth_of_tuple_property_map<0, Entry>(), 0);
}

template <typename K>
Outcome vector_of_point_with_normal(const Data<K>& d)
{
  typedef CGAL::Point_with_normal_3<K> Pwn;
  std::vector<Pwn> c;
  for (std::size_t i = 0; i < d.points.size(); ++i)
    c.emplace_back(d.points[i], d.normals[i]);
  return run_range(c, CGAL::Identity_property_map<Pwn>(), CGAL::make_normal_of_point_with_normal_map(Pwn()), 0);
}

template <typename K>
CGAL::Point_set_3<typename K::Point_3, typename K::Vector_3> point_set(const Data<K>& d)
{
  CGAL::Point_set_3<typename K::Point_3, typename K::Vector_3> ps;
  ps.add_normal_map();
  for (std::size_t i = 0; i < d.points.size(); ++i)
    ps.insert(d.points[i], d.normals[i]);
  return ps;
}

template <typename PointSet>
Outcome point_set_outcome(const PointSet& ps, typename PointSet::const_iterator first_unoriented)
{
  Outcome o;
  o.unoriented = std::size_t(std::distance(first_unoriented, ps.end()));
  for (typename PointSet::Index i : ps)
    o.entries.push_back(entry(ps.point(i), ps.normal(i)));
  return o;
}

/// Point_set_3 with its own maps, found without any named parameter.
template <typename K>
Outcome point_set_defaults(const Data<K>& d)
{
  auto ps = point_set(d);
  const auto first_unoriented = CGAL::orient_by_contraction_visibility(ps);
  return point_set_outcome(ps, first_unoriented);
}

/// Point_set_3 with point_set.parameters(), as CGAL's own functions take it.
template <typename K>
Outcome point_set_parameters(const Data<K>& d)
{
  auto ps = point_set(d);
  const auto first_unoriented = CGAL::orient_by_contraction_visibility(ps, ps.parameters());
  return point_set_outcome(ps, first_unoriented);
}

/// Point_set_3 with point_set.parameters() continued by this package's parameters.
template <typename K>
Outcome point_set_continued_parameters(const Data<K>& d)
{
  auto ps = point_set(d);
  const auto first_unoriented = CGAL::orient_by_contraction_visibility(
    ps, CGAL::parameters::orientation_parameters(ps.parameters()).number_of_neighbors(10));
  return point_set_outcome(ps, first_unoriented);
}

/// A chain of CGAL's parameters continued by this package's.
template <typename K>
Outcome vector_of_pairs_continued_chain(const Data<K>& d)
{
  typedef std::pair<typename K::Point_3, typename K::Vector_3> Pwn;
  std::vector<Pwn> c = pairs<std::vector<Pwn> >(d);
  const auto maps = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>())
                      .normal_map(CGAL::Second_of_pair_property_map<Pwn>());
  const auto first_unoriented = CGAL::orient_by_contraction_visibility(
    c, CGAL::parameters::orientation_parameters(maps).number_of_neighbors(10).attraction_weight(2.));
  Outcome o;
  o.unoriented = std::size_t(std::distance(first_unoriented, c.end()));
  for (const Pwn& p : c)
    o.entries.push_back(entry(p.first, p.second));
  return o;
}

/// The overload with the maps as arguments, and this package's own parameters.
template <typename K>
Outcome vector_of_pairs_old_interface(const Data<K>& d)
{
  typedef std::pair<typename K::Point_3, typename K::Vector_3> Pwn;
  std::vector<Pwn> c = pairs<std::vector<Pwn> >(d);
  const auto first_unoriented = CGAL::orient_by_contraction_visibility(c, CGAL::First_of_pair_property_map<Pwn>(),
                                                                       CGAL::Second_of_pair_property_map<Pwn>(),
                                                                       CGAL::parameters::number_of_neighbors(10));
  Outcome o;
  o.unoriented = std::size_t(std::distance(first_unoriented, c.end()));
  for (const Pwn& p : c)
    o.entries.push_back(entry(p.first, p.second));
  return o;
}

/// Same entries bit for bit (NaN equal to NaN).
void expect_same(const Outcome& expected, const Outcome& actual, const char* what)
{
  EXPECT_EQ(actual.unoriented, expected.unoriented) << what;
  ASSERT_EQ(actual.entries.size(), expected.entries.size()) << what;
  std::size_t different = 0;
  for (std::size_t i = 0; i < expected.entries.size(); ++i)
    for (int a = 0; a < 6; ++a)
    {
      const double x = expected.entries[i][a], y = actual.entries[i][a];
      if (!(x == y || (std::isnan(x) && std::isnan(y))))
      {
        ++different;
        break;
      }
    }
  EXPECT_EQ(different, 0u) << what << ": entries that differ from the std::vector of std::pair";
}

/// The oriented part is outward and of unit length; the unorientable points
/// are the three bad ones, in input order, untouched.
template <typename K>
void expect_correct(const Data<K>& d, const Outcome& o, double unit_tolerance)
{
  ASSERT_EQ(o.unoriented, unorientable_count);
  const std::size_t oriented = o.entries.size() - o.unoriented;
  std::size_t outward = 0;
  for (std::size_t i = 0; i < oriented; ++i)
  {
    const std::array<double, 6>& e = o.entries[i];
    const double squared_length = e[3] * e[3] + e[4] * e[4] + e[5] * e[5];
    EXPECT_NEAR(squared_length, 1., unit_tolerance);
    const double radial[3] = {e[0] - 0.5, e[1] + 1., e[2] - 2.};
    outward += radial[0] * e[3] + radial[1] * e[4] + radial[2] * e[5] > 0.;
  }
  EXPECT_GE(double(outward), 0.999 * double(oriented));
  const std::array<double, 6>& zero = o.entries[oriented];
  const std::array<double, 6>& nan_normal = o.entries[oriented + 1];
  const std::array<double, 6>& nan_point = o.entries[oriented + 2];
  EXPECT_EQ(zero[0], CGAL::to_double(d.points[17].x()));
  EXPECT_TRUE(zero[3] == 0. && zero[4] == 0. && zero[5] == 0.);
  EXPECT_TRUE(std::isnan(nan_normal[3]));
  EXPECT_EQ(nan_normal[0], CGAL::to_double(d.points[1234].x()));
  EXPECT_TRUE(std::isnan(nan_point[1]));
  EXPECT_EQ(nan_point[3], CGAL::to_double(d.normals[2999].x()));
}

template <typename K>
class Containers : public ::testing::Test
{};
typedef ::testing::Types<Cartesian_double, Epick, Cartesian_float> Kernels;
TYPED_TEST_SUITE(Containers, Kernels);

} // namespace

TYPED_TEST(Containers, EveryContainerGivesTheSameResult)
{
  const Data<TypeParam> d = make_data<TypeParam>();
  const Outcome reference = vector_of_pairs(d);
  // Normals of float kernels are rounded to float after normalisation.
  expect_correct(d, reference, std::is_same<TypeParam, Cartesian_float>::value ? 1e-6 : 1e-12);
  expect_same(reference, vector_of_tuples(d), "std::vector of std::tuple");
  expect_same(reference, vector_of_point_with_normal(d), "std::vector of CGAL::Point_with_normal_3");
  expect_same(reference, deque_of_pairs(d), "std::deque of std::pair");
  expect_same(reference, list_of_pairs(d), "std::list of std::pair");
  expect_same(reference, point_set_defaults(d), "CGAL::Point_set_3 without named parameters");
  expect_same(reference, point_set_parameters(d), "CGAL::Point_set_3 with point_set.parameters()");
  expect_same(reference, point_set_continued_parameters(d),
              "CGAL::Point_set_3 with orientation_parameters(point_set.parameters())");
  expect_same(reference, vector_of_pairs_continued_chain(d),
              "orientation_parameters(point_map(pm).normal_map(nm)) continued");
  expect_same(reference, vector_of_pairs_old_interface(d), "the overload with the maps as arguments");
}

TEST(ContainersAcrossKernels, DoubleKernelsAgreeBitForBit)
{
  expect_same(vector_of_pairs(make_data<Epick>()), vector_of_pairs(make_data<Cartesian_double>()),
              "Simple_cartesian<double> against Epick");
}

TEST(ContainersAcrossKernels, FloatKernelAgreesWithDoubleOnAlmostEveryPoint)
{
  // Not bit for bit: the float data are the double data rounded.
  const Outcome in_double = vector_of_pairs(make_data<Epick>());
  const Outcome in_float = vector_of_pairs(make_data<Cartesian_float>());
  ASSERT_EQ(in_float.unoriented, in_double.unoriented);
  const std::size_t oriented = in_double.entries.size() - in_double.unoriented;
  std::size_t agree = 0;
  for (std::size_t i = 0; i < oriented; ++i)
  {
    const std::array<double, 6>& a = in_double.entries[i];
    const std::array<double, 6>& b = in_float.entries[i];
    agree += a[3] * b[3] + a[4] * b[4] + a[5] * b[5] > 0.;
  }
  EXPECT_GE(double(agree), 0.999 * double(oriented));
}
