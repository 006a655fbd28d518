// The model loader's builder, private to model/: reads a parsed TOML document into the IR, one
// step per table in file order (symbol tables, bodies, elements, connections, loads, bonds),
// each in its own file.
#pragma once

#include <map>
#include <string>

#include <toml++/toml.h>

#include "model/model_ir.hpp"
#include "model/toml_reader.hpp"

namespace eomc::detail {

bool reserved_name(const std::string& s);

class ModelBuilder {
 public:
  ModelBuilder(const toml::table& doc, const std::string& file, int depth = 0);
  Model build();

 private:
  // load_model.cpp: the header and the shared name space.
  SourceLoc file_loc() const;
  void claim_symbol(const std::string& name, const SourceLoc& at, const char* what);
  void read_header();
  void extend(const std::string& base, const SourceLoc& at);
  const toml::array* array_of_tables(const char* key) const;

  // read_symbol_tables.cpp
  void read_parameters();
  void read_derived();
  void read_coordinates();
  void read_inputs();

  // read_bodies.cpp
  void read_bodies();
  void check_point(const PointRef& ref, const std::string& what);

  // read_elements.cpp
  const Input* find_input(const std::string& name) const;
  void read_elements();
  Spring read_spring(const toml::table& t, const std::string& where, const SourceLoc& at);
  Beam read_beam(const toml::table& t, const std::string& where, const SourceLoc& at);
  Beam2 read_beam2(const toml::table& t, const std::string& where, const SourceLoc& at);
  Torsion read_torsion(const toml::table& t, const std::string& where, const SourceLoc& at);
  // read_force_laws.cpp: nonlinear laws on springs, [[amend]] of a base model's elements, and
  // the check that every switch names a contact.
  void read_law_keys(const toml::table& t, Spring& s, const std::string& where);
  ForceLaw read_law(const toml::node& n, const std::string& where);
  void read_amendments();
  void check_switches();

  // read_multibody.cpp: large motion's [model] motion and plane, [ground] points, [[joints]]
  // (a tree: each body the child of one joint), and the keys small-motion bodies and springs
  // have that large-motion ones must not.
  void read_motion(const toml::table& header);
  void read_ground();
  void read_joints();
  void check_joint_tree();
  void check_ground_point(const PointRef& ref, const std::string& what);

  // read_joints_and_loads.cpp
  void read_connections();
  void read_loads();
  void read_bonds();

  const toml::table& doc_;
  Reader r_;
  Model m_;
  std::map<std::string, SourceLoc> symbols_;
  int depth_ = 0;  // how many files extend this one (cycle guard)
};

}  // namespace eomc::detail
