// Stresses at a beam section end from its section forces: bending, torsion, axial, von Mises.
#pragma once

namespace eomc::rt {

// Cross-section properties in one consistent unit system: second moment of area I (either
// bending plane: the sections are symmetric), polar moment J, outer fibre distance c, area
// (0 when unknown: then no axial stress).
struct SectionProperties {
  double I = 0, J = 0, c = 0, area = 0;
};

// A thin or thick circular tube (wall = outer_diameter / 2 is a solid bar), inner diameter
// d = D - 2 wall: I = pi (D^4 - d^4) / 64, J = 2 I, c = D / 2, area = pi (D^2 - d^2) / 4.
SectionProperties tube_section(double outer_diameter, double wall);

struct SectionStress {
  double bending_moment = 0;  // |M_b|, the moment perpendicular to the axis
  double torque = 0;          // T, the moment about the axis (signed as given)
  double axial_force = 0;     // N, tension positive
  double sigma_b = 0;         // M_b c / I, at the outer fibre in the bending plane
  double tau = 0;             // |T| c / J, at the outer fibre
  double sigma_axial = 0;     // N / area (0 when the area is unknown)
  double von_mises = 0;       // sqrt((sigma_b + |sigma_axial|)^2 + 3 tau^2)
};

// The stresses of one section end. m1, m2: the moment components along the two axes
// perpendicular to the beam's axis; t: the component along it; n: the axial force, tension
// positive. Von Mises at the outer fibre where bending and axial stress add (the worst fibre);
// transverse shear is neglected (it vanishes at that fibre), so the state there is one normal
// stress and the torsional shear.
SectionStress section_stress(const SectionProperties& s, double n, double m1, double m2, double t);

}  // namespace eomc::rt
