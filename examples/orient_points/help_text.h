// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The text of orient_points --help, with the defaults of the library and of
// the tool filled in.

#ifndef ORIENT_POINTS_HELP_TEXT_H
#define ORIENT_POINTS_HELP_TEXT_H

#include "normal_neighbors.h" // the bounds of --normal-neighbors auto

#include <CGAL/orient_by_contraction_visibility.h> // Defaults

#include <sstream>
#include <string>

namespace orient_points {

/// What --help prints.
inline std::string help_text()
{
  typedef CGAL::Orient_by_contraction_visibility::Defaults D;
  std::string text =
    R"(Usage: orient_points INPUT -o OUTPUT [options]

Orients the normals of the point set INPUT (.xyz, .pwn, .ply, .off, with or
without normals) by global contraction and visibility voting (or by CGAL's
minimum spanning tree) and writes the points, in INPUT's order, with unit
normals to OUTPUT. INPUT's own normals are used with --normals input only.
The reconstruction uses the oriented points only; the picture shows all the
points with finite coordinates, the unoriented ones in grey.

An .xyz or .pwn INPUT is "x y z" or "x y z nx ny nz" per line; columns 4-6
that are integers 0-255 and not unit triples are read as colours, 4 or 5
columns as x y z and extra values (column_4, column_5), never as normals, and
columns after the 6th as extra values (column_7...).

Output:
  -o, --output FILE          .ply (binary unless --ascii): INPUT's points
                             with all their properties (colours, labels,
                             extra columns), in type (coordinates and
                             normals as double), the normals replaced; .xyz
                             or .pwn: "x y z nx ny nz" per line
  --ascii                    write PLY files as text
  --confidence               add each point's visibility vote to the PLY
                             OUTPUT as the int property "confidence"
  --drop-unoriented          leave out the points whose normal could not be
                             oriented; by default they are kept in place with
                             the normal 0 0 0 (stderr says how many)
  --reconstruct MESH         Poisson surface reconstruction of the oriented
                             points to MESH (.off, .ply or .obj)
  --mesh-resolution F        the surface mesher's approximation distance,
                             F times the average spacing S of the points:
                             smaller is finer (default 0.15; CGAL's own
                             0.375 gives about a third of the vertices)
  --trim T                   remove the faces of the Poisson surface farther
                             than T S from the points (its balloon over an
                             open scan's far side; default 3; 0: keep the
                             closed surface)
  --render PICTURE.png       splat the points: normal towards the eye lit in
                             orange, away from the eye in black (wrong on a
                             closed surface seen from outside, not on an
                             open one seen from behind), unoriented in grey
  --size WxH                 picture size in pixels (default 800x800)
  --view X,Y,Z               direction from the points to the eye
                             (default: automatic, a three-quarter view of the
                             widest side)
  --up X,Y,Z                 world direction shown upwards (default 0,0,1
                             for points that spread in z less than half as
                             far as in x and y, a terrain or a city; 0,1,0
                             otherwise)
  --quiet                    nothing on stderr but an error or the note on
                             points left unoriented; otherwise a progress
                             bar (on a terminal, for stages that take more
                             than half a second) and one summary line per
                             stage, with its time, as the stage ends

Thinning (before the normals; OUTPUT then holds the points kept, in
INPUT's order):
  --remove-outliers F        leave out the points whose root mean square
                             distance to their 24 nearest neighbours
                             exceeds F times the points' mean distance to
                             them (CGAL::remove_outliers; F > 0, e.g. 2)
  --simplify F               keep one point per cell of a grid of F times
                             the average spacing (mean distance to the 6
                             nearest neighbours; CGAL::grid_simplify_point_set;
                             F > 0, e.g. 2 keeps about a third)

Unoriented normals:
  --normals jet|pca|input    jet fitting (default), PCA, or the normals of
                             INPUT (an error when INPUT has none)
  --normal-neighbors K|auto  neighbours for jet and PCA; auto (default):
                             CGAL's scale estimate at @NQ@ of the points,
                             taken within @NK@ (more under noise)

Orientation:
  --method NAME              contraction-visibility (default): the paper's
                             method, CGAL::orient_by_contraction_visibility();
                             mst: CGAL::mst_orient_normals() on each
                             connected piece of its neighbour graph;
                             none: keep the normals as they are (to render or
                             reconstruct an oriented file)
  contraction-visibility:
  --neighbors K              nearest neighbours, of which the K/2 closest in
                             the tangent-favoured distance are kept
                             (default @K@, at least 1)
  --viewpoints N             6 (cube face centres), 14 (face centres and
                             corners: default) or 26 (and edge midpoints) on
                             a cube around the points' bounding box
  --viewpoints-file FILE     scanner positions in INPUT's coordinates, one
                             "x y z" per line, instead of the cube: what a
                             scanner sees faces it
  --sensor-properties X,Y,Z  the names of INPUT's three properties (PLY
                             properties, or an .xyz file's column_N) that
                             hold each point's scanner position in INPUT's
                             coordinates: each point gets the side of its
                             normal that faces its own scanner
  --scan-index-property NAME the name of INPUT's property (a PLY integer
                             property, or an .xyz file's column_N) that
                             numbers each point's scanner among the lines of
                             --viewpoints-file, the first 0: each point gets
                             the side of its normal that faces its own scanner
  --closed                   every piece of INPUT samples a closed surface
                             (an object to reconstruct): with the cube, no
                             piece is taken for an open sheet, so a closed
                             part thinner than the noise keeps both faces;
                             wrong for terrains, facades, one-sided scans
  --hpr-exponent G           hidden point removal radius R = max|q| * 10^G
                             (default @G@; 0 < G <= 100)
  --normal-offset D          0: the views compare each point with its
                             contracted point (the paper's, default @NO@);
                             D > 0: no contraction, they compare the ends
                             x +- D E n of each normal (0.25 is 8-16 %
                             faster, as good on closed shapes, a little
                             worse on open sheets)
  --attraction-weight W      W_H of the contraction (default @WH@; W > 0)
  --contraction-weight W     W_L of the contraction (default @WL@, E the
                             mean neighbourhood extent; W > 0)
  --confidence-scales A,B..  scales a of the first smoothing's weights
                             W(c) = a c^2 to try, the most consistent result
                             kept (default @CS@; 1 alone is the paper's)
  --solved-points N|all      solve the method on at most N points and carry
                             the signs to the others (default @SP@); all:
                             solve every point, as the paper does
  mst:
  --mst-neighbors K          neighbours of the Riemannian graph (default 18,
                             at least 2)

  -h, --help                 this text

On failure: exit status 1 and one error line on stderr. A file is written
(to a temporary renamed onto it) only when its stage succeeds, in the order
OUTPUT, PICTURE, MESH: a failed reconstruction keeps OUTPUT and PICTURE, and
the error line names the files written; any earlier failure creates or
overwrites none.
)";
  auto fill = [&text](const std::string& key, const std::string& value) {
    const std::size_t at = text.find(key);
    if (at != std::string::npos)
      text.replace(at, key.size(), value);
  };
  auto number = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  fill("@K@", std::to_string(D::number_of_neighbors));
  fill("@G@", number(D::hpr_radius_exponent));
  fill("@NO@", number(D::normal_offset));
  fill("@WH@", number(D::attraction_weight));
  fill("@WL@", "1/(" + number(1. / D::contraction_factor) + "E)");
  std::string scales;
  for (double a : D::confidence_weight_scales())
    scales += (scales.empty() ? "" : ",") + number(a);
  fill("@CS@", scales);
  fill("@SP@", std::to_string(D::maximum_number_of_solved_points));
  fill("@NQ@", std::to_string(scale_queries));
  fill("@NK@", std::to_string(fewest_normal_neighbors) + "-" + std::to_string(most_normal_neighbors));
  return text;
}

} // namespace orient_points

#endif // ORIENT_POINTS_HELP_TEXT_H
