// Protection property 3(a) of the seed paper (section 3) for one ball
// B = B(c, R) around a protecting-ball center c: the normals of each patch
// incident to c vary by at most a bound inside B, so a ball shrinks with
// the curvature and wrapping of its patches, not only with its distance to
// other elements.
//
// On a polyhedral patch the normal at c is not one vector when c lies on an
// edge or vertex of several of the patch's triangles (its star at c): a
// cylinder's seam, a cone's apex. The paper's single normal then has no
// meaning, and holding the star's own spread to the bound could never be
// met by shrinking. So the variation is measured against the star, here
// the triangles sharing a vertex with a triangle at c (an input's thin
// triangles next to a curve would otherwise push a ball to the floor): each
// triangle B meets is compared with the nearest normal of the star. The
// star then varies by 0, and shrinking B always ends at it.
#pragma once

#include "mesher/patch_boxes.h"
#include "psc/psc.h"

namespace delpsc::mesher {

// The largest angle (radians) between the normal of a triangle of `patch`
// that the open ball B(c, R) meets and the nearest normal of the patch's
// star at c (the triangles sharing a vertex with those within a rounding
// tolerance of c, or with the nearest triangle when none is). Oriented normals when the patch bounds a volume
// (its triangles are then consistently oriented, psc-format.md), otherwise
// unoriented (a fold of the surface reads as its supplement). 0 when the
// ball misses the patch; degenerate triangles have no normal and are left
// out.
// With `boxes`, only the triangles whose box comes near the ball are measured.
double patch_normal_variation(const Psc& psc, int patch, const Point3& c, double R,
                              const PatchBoxes* boxes = nullptr);

}  // namespace delpsc::mesher
