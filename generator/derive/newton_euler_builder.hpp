// The Newton-Euler route's builder, private to derive/: one pass over the model that puts the
// forces of every element, connection and load on the bodies at their points (the element
// steps, newton_euler_elements.cpp), then writes each body's balances and the interaction
// system (newton_euler_route.cpp).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "derive/kinematics.hpp"
#include "derive/linear_form.hpp"
#include "derive/newton_euler_route.hpp"
#include "derive/system_columns.hpp"
#include "model/symbols.hpp"

namespace eomc::detail {

const char* axis_letter(int i);
Vec3 add(const Vec3& a, const Vec3& b);
Vec3 scale(const GiNaC::ex& s, const Vec3& a);
Vec3 neg(const Vec3& a);
Vec3 unit(int i);

// Loads acting on one body: forces at positions relative to G, and couples.
struct BodyLoads {
  Vec3 force{0, 0, 0};
  Vec3 moment{0, 0, 0};  // about G
  void at(const Vec3& r, const Vec3& f) {
    force = add(force, f);
    moment = add(moment, cross(r, f));
  }
  void couple(const Vec3& m) { moment = add(moment, m); }
};

class NewtonEulerBuilder {
 public:
  NewtonEulerBuilder(const SymbolTable& s, const Kinematics& k);
  NewtonEulerResult build();

 private:
  using ex = GiNaC::ex;

  // A beam section's geometry, read once for its steps.
  struct SectionGeometry {
    ex L;
    ex EI;
    std::optional<ex> JG;
    Vec3 axis, span;           // span: root point to tip point
    Vec3 root_r, tip_r;        // the end points relative to their bodies' G
    Vec3 du, dphi;             // tip motion relative to the root's rigid extension
  };
  // The section's end forces and moments (interaction unknowns), on the bodies.
  struct SectionEndLoads {
    Vec3 tipF, tipM, rootF, rootM;
  };

  // Shared steps (newton_euler_route.cpp).
  ex unknown(const std::string& name);
  void guides();
  std::vector<ex> generalized(const std::string& body, const Vec3& r, const Vec3& f, const Vec3& m) const;
  static void accumulate(std::vector<ex>& into, const std::vector<ex>& q);
  static LinearSystem generalized_force_system(const SymbolTable& s, const std::vector<ex>& Q);
  LinearSystem empty_system() const;
  void add_part(const char* kind, const std::string& name, const std::vector<ex>& Q);
  void bodies();
  void assemble_interaction_system();

  // The element steps (newton_euler_elements.cpp).
  ex input_motion(const Spring& s) const;
  void shared_force(const std::string& name, const ex& form, const ex& law);
  void spring(const Element& e, const Spring& s);
  void beam(const Element& e, const Beam& b);
  SectionGeometry section_geometry(const Element& e, const Beam& b);
  SectionEndLoads section_end_unknowns(const std::string& name);
  void hold_section_axially(const std::string& name, const Beam& b, const SectionGeometry& g, const SectionEndLoads& s);
  void put_section_loads_on_bodies(const Beam& b, const SectionGeometry& g, const SectionEndLoads& s);
  void section_balance_rows(const std::string& name, const SectionGeometry& g, const SectionEndLoads& s);
  std::pair<Vec3, Vec3> section_compliance_rows(const std::string& name, const SectionGeometry& g, const SectionEndLoads& s,
                                                int axis_index);
  void torsion(const Element& e, const Torsion& t);
  void beam2(const Element& e, const Beam2& b);
  void connection(const Connection& c);
  void load(const Load& l);
  void weights();

  const SymbolTable& sym_;
  const Kinematics& kin_;
  size_t n_ = 0;
  SymbolIndex coordinates_;
  SystemColumns* totals_ = nullptr;  // the sum of the parts, collected sparsely as they are added
  GiNaC::exmap to_accel_;
  std::map<std::string, BodyLoads> loads_;
  std::set<std::string> used_;
  std::map<std::string, std::set<int>> held_;  // body -> directions (0-5) a reaction holds
  std::vector<std::pair<std::string, ex>> rows_;
  NewtonEulerResult out_;
};

}  // namespace eomc::detail
