// The symbol table: every GiNaC symbol of a model, created in one place, in model order.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "model/expression_parser.hpp"
#include "model/model_ir.hpp"

namespace eomc {

// Which kinds of names an expression may use.
enum Scope : unsigned {
  scope_parameters = 1u << 0,
  scope_coordinates = 1u << 1,
  scope_road_inputs = 1u << 2,
  scope_load_inputs = 1u << 3,
};

// Lexing shared by the expression parser and the `when` condition reader: the end of the number
// literal at s[i] (digits and dots, then an exponent only when digits follow: "1e3", "2.5E-4";
// in "2e" the number ends before the e), and the characters of identifiers.
size_t number_literal_end(const std::string& s, size_t i);
bool identifier_start(char c);
bool identifier_char(char c);

// Exact rational of a decimal literal such as "1.83", "-0.07", "1.33e+06" (std::invalid_argument
// for anything else, or a decimal exponent beyond ±400).
GiNaC::numeric exact_rational(const std::string& decimal);

class SymbolTable {
 public:
  // Creates the symbols of parameters, derived parameters, coordinates (with their rates and
  // accelerations) and inputs (with the rates of road inputs), in model order, and parses
  // every derived parameter. GiNaC orders terms by creation order: creating symbols here
  // and nowhere else makes printed and emitted text reproducible.
  // `overrides` replaces plain parameter values by name (a derived or unknown name is a
  // usage error, exit code 1).
  explicit SymbolTable(const Model& model, const std::map<std::string, GiNaC::numeric>& overrides = {});

  // Parses an expression, allowing only names in `scope` that are already defined.
  // Unknown names, names outside the scope and syntax errors throw ModelError at the
  // offending column.
  GiNaC::ex parse(const ExprText& e, unsigned scope, const std::string& what) const;
  // The same, with `locals` (names that stand for the given expressions, such as a force law's
  // e and e_dot) resolved before the model's names.
  GiNaC::ex parse_with(const ExprText& e, unsigned scope, const std::string& what,
                       const std::map<std::string, GiNaC::ex>& locals) const;

  const Model& model() const { return model_; }
  size_t n_coordinates() const { return x_.size(); }
  const GiNaC::symbol& x(size_t i) const { return x_[i]; }      // coordinate
  const GiNaC::symbol& v(size_t i) const { return v_[i]; }      // its rate
  const GiNaC::symbol& a(size_t i) const { return a_[i]; }      // its acceleration
  const std::vector<GiNaC::symbol>& coordinates() const { return x_; }
  const std::vector<GiNaC::symbol>& rates() const { return v_; }
  const std::vector<GiNaC::symbol>& accelerations() const { return a_; }

  // Road inputs y, their rates y_dot, and load inputs F, each in model order.
  const std::vector<GiNaC::symbol>& road() const { return y_; }
  const std::vector<GiNaC::symbol>& road_rates() const { return ydot_; }
  const std::vector<GiNaC::symbol>& loads() const { return f_; }
  const std::vector<std::string>& road_names() const { return y_names_; }
  const std::vector<std::string>& load_names() const { return f_names_; }
  std::vector<std::string> coordinate_names() const;

  // loads() and load_names() go on past the load inputs with columns that are not inputs: the
  // weight "gravity" (1 in a run from the unstressed reference, 0 about equilibrium) when the
  // model has gravity, then the tension "<element>.force" of every nonlinear spring.
  size_t n_load_inputs() const { return n_load_inputs_; }
  bool has_gravity() const { return model_.gravity.has_value(); }
  const GiNaC::symbol& gravity() const;
  const GiNaC::symbol& element_force(const std::string& element) const;
  bool has_nonlinear_elements() const { return !element_force_index_.empty(); }

  // Any symbol of the model by name (throws std::out_of_range if absent).
  const GiNaC::symbol& named(const std::string& name) const { return table_.at(name).sym; }

  // Symbol of a road input by name (throws std::out_of_range if absent).
  const GiNaC::symbol& road_input(const std::string& name) const;

  // Parameters (plain and derived) in model order.
  const std::vector<GiNaC::symbol>& parameters() const { return p_; }
  // Exact values of all parameters; derived ones evaluated from their definitions in order.
  // `overrides` replaces plain parameter values by name before derived ones are evaluated.
  GiNaC::exmap parameter_values(const std::map<std::string, GiNaC::numeric>& overrides = {}) const;
  // Derived parameter symbol -> its definition in terms of earlier parameters.
  const GiNaC::exmap& derived_definitions() const { return derived_; }

  // Interaction forces and moments, the unknowns of the Newton-Euler route besides the
  // accelerations, in model order: per spring its force; per beam section the force and
  // moment components (global X, Y, Z) on the tip body and on the root body; per connection
  // the reaction components in the directions it constrains, on the body of its second point;
  // per body and direction an implicit guide to ground ("guide.M1.FY"), used by the
  // Newton-Euler route where the body's motion has no component in that direction.
  struct InteractionSymbol {
    GiNaC::symbol sym;
    std::string name;   // "K11", "axle_left_inner.tip.FX", "left_front_bearing.MZ"
    std::string owner;  // element or connection name
  };
  const std::vector<InteractionSymbol>& interactions() const { return interactions_; }
  const GiNaC::symbol& interaction(const std::string& name) const;

  // `e` with every derived parameter replaced by its definition, down to plain parameters:
  // identities that hold through a definition (D64 = D62 - D63) then show as zero.
  GiNaC::ex without_derived(const GiNaC::ex& e) const;

  // x -> x_dot and y -> y_dot: the time derivative of an expression linear in x and y
  // with constant coefficients.
  GiNaC::ex rate_of(const GiNaC::ex& e) const;
  const GiNaC::exmap& to_rates() const { return to_rates_; }

 private:
  struct Entry {
    GiNaC::symbol sym;
    Scope kind;
    size_t order;  // creation order in the model, for "used before definition"
    SourceLoc loc;
  };
  void add(const std::string& name, const std::string& tex, Scope kind, const SourceLoc& loc);
  GiNaC::ex parse_sized(const ExprText& e, unsigned scope, const std::string& what, const std::map<std::string, GiNaC::ex>& locals,
                        ExpandedSize* size) const;

  const Model& model_;
  std::map<std::string, Entry> table_;
  std::map<std::string, size_t> derived_order_;  // derived name -> its order, for forward use
  size_t parsing_limit_ = SIZE_MAX;             // names with order >= limit are not yet defined
  std::vector<GiNaC::symbol> p_, x_, v_, a_, y_, ydot_, f_;
  std::vector<std::string> y_names_, f_names_;
  std::vector<std::string> plain_names_;
  std::vector<InteractionSymbol> interactions_;
  std::map<std::string, size_t> interaction_index_;
  std::map<std::string, size_t> element_force_index_;  // into f_
  size_t n_load_inputs_ = 0;
  std::vector<GiNaC::numeric> plain_values_;
  GiNaC::exmap derived_, to_rates_;
  // Each derived parameter's definition's expanded size with the derived parameters it uses
  // written out (route_check and the Newton-Euler route expand items so), for the parser.
  std::map<std::string, ExpandedSize> derived_size_;
};

// Default LaTeX name: leading letters, then the rest as a subscript ("J1X" -> "J_{1X}").
std::string default_tex(const std::string& name);

}  // namespace eomc
