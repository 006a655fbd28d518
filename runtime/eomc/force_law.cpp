// Force laws: each branch with its exact partial derivatives.
#include "eomc/force_law.hpp"

#include <cmath>

namespace eomc::rt {

LawValue evaluate_law(const ForceLaw& law, double e, double edot, std::vector<double>& variables) {
  LawValue v;
  switch (law.kind) {
    case ForceLaw::Kind::linear:
      v = {law.k * e + law.c * edot, law.k, law.c};
      break;
    case ForceLaw::Kind::contact: {
      // Pushes only: in contact (e <= 0) T = min(k e + c e', 0); a rebounding damper cannot pull.
      if (!in_contact(e)) break;
      double T = law.k * e + law.c * edot;
      if (T <= 0) v = {T, law.k, law.c};
      break;
    }
    case ForceLaw::Kind::gap:
      if (law.tension_side && e - law.clearance >= 0) v = {law.k * (e - law.clearance) + law.c * edot, law.k, law.c};
      else if (law.compression_side && -e - law.clearance >= 0) v = {law.k * (e + law.clearance) + law.c * edot, law.k, law.c};
      break;
    case ForceLaw::Kind::progressive: {
      double T = law.k * e, dT = law.k, p = e;  // p = e^(i+1)
      for (size_t i = 0; i < law.coefficients.size(); ++i) {
        dT += static_cast<double>(i + 2) * law.coefficients[i] * p;
        p *= e;
        T += law.coefficients[i] * p;
      }
      v = {T + law.c * edot, dT, law.c};
      break;
    }
    case ForceLaw::Kind::asymmetric_damping: {
      double c = edot >= 0 ? law.rebound : law.bound;
      v = {law.k * e + c * edot, law.k, c};
      break;
    }
    case ForceLaw::Kind::expression: {
      size_t n = variables.size();
      variables[n - 2] = e;
      variables[n - 1] = edot;
      v = {law.force.evaluate(0, variables.data()), law.d_de.evaluate(0, variables.data()), law.d_dedot.evaluate(0, variables.data())};
      break;
    }
  }
  return v;
}

std::vector<const char*> law_switching_names(const ForceLaw& law) {
  switch (law.kind) {
    case ForceLaw::Kind::contact: return {"contact"};
    case ForceLaw::Kind::gap: {
      std::vector<const char*> names;
      if (law.tension_side) names.push_back("tension stop");
      if (law.compression_side) names.push_back("compression stop");
      return names;
    }
    case ForceLaw::Kind::asymmetric_damping: return {"rate"};
    default: return {};
  }
}

int law_switching_functions(const ForceLaw& law, double e, double edot, double* g) {
  switch (law.kind) {
    case ForceLaw::Kind::contact: g[0] = -e; return 1;
    case ForceLaw::Kind::gap: {
      int n = 0;
      if (law.tension_side) g[n++] = e - law.clearance;
      if (law.compression_side) g[n++] = -e - law.clearance;
      return n;
    }
    case ForceLaw::Kind::asymmetric_damping: g[0] = edot; return 1;
    default: return 0;
  }
}

}  // namespace eomc::rt
