// The exact 2D equilibrium shapes of a drop at rest against solid walls, no gravity: the
// references of the static caps and the placement of cap bodies.
#pragma once

namespace droplet_sph {

// The exact 2D equilibrium of a drop of area A at angle theta (radians), no gravity: an arc
// of radius R meeting the wall(s) at theta. `wetted` is the length of wall it covers (what
// Diagnostics measures as the spread), `height` its highest point above the wall.
struct Cap {
  double radius, wetted, height;
  double bulge = 1.0;  // +1 the arc bulges out of the liquid (pressure alpha / R above the gas), -1 a
                       // concave meniscus (below it), 0 a straight surface (a wedge at theta = 90 - phi / 2)
};
// On a flat wall: A = R^2 (theta - sin theta cos theta), wetted 2 R sin theta,
// height R (1 - cos theta).
Cap exactCap(double area, double theta);
// In a 90-degree corner of two walls with theta on both: exactWedgeCap at phi = 90 degrees
// measured along one wall (wetted L from the corner, height above that wall). Only for
// theta > 45 degrees (the arc bulges out of the corner); NaN fields below, where the surface
// is a concave meniscus filling the corner (Concus-Finn).
Cap exactCornerCap(double area, double theta);
// On a circular solid of radius Rs (a fibre, a cylinder): the drop's circle
// (radius R, centre d from the solid's) meets it at theta inside the liquid, so
// d^2 = Rs^2 + R^2 - 2 R Rs cos theta, and the liquid is the part of the drop's disc outside
// the solid: A = pi R^2 - lens(R, Rs, d), R found by bisection. Wetted: the arc 2 Rs phi,
// cos phi = (Rs^2 + d^2 - R^2) / (2 Rs d); height above the solid d + R - Rs. The flat cap as
// Rs grows.
Cap exactCylinderCap(double area, double solidRadius, double theta);
// In a wedge of opening phi (a solid's reflex vertex) with theta on both faces: by
// symmetry the surface is an arc across the wedge, meeting each face L from the apex. With
// a = phi / 2 and the arc's half-angle psi = theta + a - 90 degrees (> 0 bulging out, < 0 a
// concave meniscus, 0 straight), the liquid is the triangle under the chord plus the signed
// segment: A = L^2 (sin a cos a + sin^2 a (psi - sin psi cos psi) / sin^2 psi). Wetted: 2 L
// along the faces; radius L sin a / |sin psi| (infinite when straight); height: the largest
// distance from the faces of a point of the arc (sampled; the arc's top for psi <= 90 - a).
Cap exactWedgeCap(double area, double phi, double theta);
// The drop's circle centre distance d of that shape (for placing it).
double cylinderCapDistance(double R, double solidRadius, double theta);

}  // namespace droplet_sph
