// Beam section stresses: the tube's properties and the outer-fibre stresses of one section end.
#include "eomc/section_stress.hpp"

#include <cmath>
#include <numbers>

namespace eomc::rt {

SectionProperties tube_section(double outer_diameter, double wall) {
  const double D = outer_diameter, d = outer_diameter - 2 * wall;
  SectionProperties s;
  s.I = std::numbers::pi * (D * D * D * D - d * d * d * d) / 64;
  s.J = 2 * s.I;
  s.c = D / 2;
  s.area = std::numbers::pi * (D * D - d * d) / 4;
  return s;
}

SectionStress section_stress(const SectionProperties& s, double n, double m1, double m2, double t) {
  SectionStress r;
  r.bending_moment = std::hypot(m1, m2);
  r.torque = t;
  r.axial_force = n;
  r.sigma_b = r.bending_moment * s.c / s.I;
  r.tau = std::fabs(t) * s.c / s.J;
  r.sigma_axial = s.area > 0 ? n / s.area : 0;
  const double normal = r.sigma_b + std::fabs(r.sigma_axial);
  r.von_mises = std::sqrt(normal * normal + 3 * r.tau * r.tau);
  return r;
}

}  // namespace eomc::rt
