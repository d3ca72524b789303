// The mesh cut along the tiling's curves, each piece labelled with the strip that covers it
// (thesis 3.2: a strip is the region between a curve and the next one outward, or the
// boundary; docs/algorithm.md §6).
//
// How pieces get their strip: every face is split along the curve runs crossing it (each run
// a polyline from the face's boundary, or from a run already split along, to the same); the
// pieces that meet along a mesh edge not covered by a curve are one region; a region is the
// strip whose inner curve runs along it on the strip's own side (left of a side +1 curve, right
// of a side −1 curve, both sides of S: A1 left, B1 right). Where several curves coincide (a
// severed chain along its parent, thesis 3.5) the region beside them belongs to the outermost
// one's strip: each region takes the strip of highest order among the curves bounding it that
// way.
#pragma once

#include "output/sheets/workshop_tiling.h"

#include <array>
#include <vector>

namespace straightstrip {

struct FacePiece {
  int face = -1;
  std::vector<std::array<double, 2>> bary;  // corners as (b1, b2) of the face, counter-clockwise
  int strip = -1;                           // index into WorkshopTiling::strips; −1 unlabelled
  double area = 0;
};

struct StripFaces {
  std::vector<FacePiece> pieces;
  long runs = 0, runs_not_split = 0;  // curve runs through faces; those no piece could be split by
  long coincident_runs = 0;           // runs along a cut already made (a chain along its parent)
  long unlabelled_pieces = 0;
  std::vector<double> strip_area;     // per strip, Σ of its pieces' areas
};

StripFaces cut_mesh_along_curves(const WorkshopTiling& tiling);

// The point of face f at (b1, b2).
Xyz face_point(const check_detail::CheckMesh& mesh, int f, const std::array<double, 2>& b);

}  // namespace straightstrip
