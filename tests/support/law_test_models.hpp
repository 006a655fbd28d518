// Small rt::ForceLawModel instances built by hand (no generator): one mass on the ground through
// a linear spring k0 and any force laws, each law's elongation the mass's height x (e = x,
// e' = x'), optionally under gravity. The runtime's event logic is the same for an interpreted
// model and an emitted one (both are rt::ForceLawModel over an rt::NonlinearModel), so these
// exercise it with the real force laws, switching functions and switches.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "eomc/force_law_model.hpp"
#include "test_systems.hpp"

namespace eomc::testing {

inline rt::ExpressionProgram constant_program(double v) {
  rt::ExpressionProgram p;
  p.code.push_back({rt::Op::constant, v, 0});
  p.max_depth = 1;
  return p;
}

// The linear part: m x'' + k0 x = -m g (if gravity) - sum_k T_k; inputs [gravity; T_1..T_n].
inline std::shared_ptr<const rt::NonlinearProgram> law_mass_program(double m, double k0, bool gravity, double g,
                                                                    const std::vector<rt::LawProgram>& laws) {
  auto p = std::make_shared<rt::NonlinearProgram>();
  rt::ModelProgram& lin = p->linear;
  lin.name = "law_mass";
  lin.dynamic = {0};
  lin.coordinate_names = {"x"};
  auto one = [](int rows, int cols, double v) {
    rt::MatrixProgram mp;
    mp.rows = rows;
    mp.cols = cols;
    if (v != 0) mp.entries.push_back({0, 0, constant_program(v)});
    return mp;
  };
  lin.M = one(1, 1, m);
  lin.C = one(1, 1, 0);
  lin.K = one(1, 1, k0);
  lin.B_road = one(1, 0, 0);
  lin.B_road_rate = one(1, 0, 0);
  const int n_loads = (gravity ? 1 : 0) + static_cast<int>(laws.size());
  lin.B_load.rows = 1;
  lin.B_load.cols = n_loads;
  int col = 0;
  if (gravity) {
    lin.B_load.entries.push_back({0, col++, constant_program(-m * g)});
    lin.input_names.push_back("gravity");
  }
  for (const rt::LawProgram& l : laws) {
    lin.B_load.entries.push_back({0, col++, constant_program(-1.0)});
    lin.input_names.push_back(l.name + ".T");
  }
  p->n_inputs = 0;
  p->gravity = gravity;
  p->laws = laws;
  p->G.rows = static_cast<int>(laws.size());
  p->G.cols = 1;
  for (int k = 0; k < static_cast<int>(laws.size()); ++k) p->G.entries.push_back({k, 0, constant_program(1.0)});
  p->H.rows = static_cast<int>(laws.size());
  p->H.cols = 0;
  return p;
}

inline rt::LawProgram law(const std::string& name, rt::ForceLaw::Kind kind, double k, double c = 0) {
  rt::LawProgram l;
  l.name = name;
  l.kind = kind;
  l.k = constant_program(k);
  l.c = constant_program(c);
  return l;
}

inline rt::LawProgram gap_law(const std::string& name, double k, double clearance, bool tension, bool compression) {
  rt::LawProgram l = law(name, rt::ForceLaw::Kind::gap, k);
  l.clearance = constant_program(clearance);
  l.tension_side = tension;
  l.compression_side = compression;
  return l;
}

inline rt::LawProgram asymmetric_law(const std::string& name, double k, double bound, double rebound) {
  rt::LawProgram l = law(name, rt::ForceLaw::Kind::asymmetric_damping, k);
  l.bound = constant_program(bound);
  l.rebound = constant_program(rebound);
  return l;
}

inline rt::ForceLawModel law_mass(double m, double k0, bool gravity, double g, const std::vector<rt::LawProgram>& laws) {
  return rt::ForceLawModel(law_mass_program(m, k0, gravity, g, laws));
}

}  // namespace eomc::testing
