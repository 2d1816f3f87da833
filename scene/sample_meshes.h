#pragma once
// The synthetic instruments and implants of the sample scenes, in mm.
#include "scene/mesh.h"

namespace dovetail {

// A cranial plate: a spherical cap of `radius` (the skull's curvature) and
// `halfAngleDegrees` across, `thickness` thick, closed at its rim; centred on
// +z at the cap's top. About 4k triangles at the default resolution.
Mesh cranialPlate(double radius = 70.0, double halfAngleDegrees = 28.0, double thickness = 2.5, int rings = 24,
                  int segments = 40);
// A scalpel along +x from the origin (the blade's tip) : a tapered blade and
// a handle, about 400 triangles.
Mesh scalpel(double bladeLength = 40.0, double handleLength = 110.0);
// A glass container: an open cylinder with a wall and a bottom, `wall` thick.
Mesh glassContainer(double radius = 30.0, double height = 70.0, double wall = 2.0, int segments = 64);
// The liquid inside the container: a closed cylinder, `level` high, clear of
// the glass by 0.5 mm (coincident surfaces would have no order).
Mesh containerLiquid(double radius = 27.5, double level = 45.0, int segments = 64);

}  // namespace dovetail
