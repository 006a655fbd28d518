// Large-motion models written by hand as MultibodyEquations (the contract the routes produce),
// for the runtime, emission and benchmark tests: closed forms from the textbook Lagrangians.
#pragma once

#include <string>
#include <vector>

#include <fmt/format.h>
#include <ginac/ginac.h>

#include "derive/multibody_equations.hpp"

namespace eomc::test {

namespace detail {

inline void add_parameter(MultibodyEquations& eq, const std::string& name, double value) {
  eq.parameters.emplace_back(name);
  eq.parameter_names.push_back(name);
  eq.parameter_values.push_back(value);
}

inline void add_coordinates(MultibodyEquations& eq, const std::vector<std::string>& names, const std::vector<bool>& angle) {
  for (const auto& c : names) eq.q.emplace_back(c);
  for (const auto& c : names) eq.qd.emplace_back(c + "_dot");
  for (const auto& c : names) eq.qdd.emplace_back(c + "_ddot");
  eq.coordinate_names = names;
  eq.is_angle = angle;
}

}  // namespace detail

// A point mass m on a massless rod l, theta from the downward vertical: m l^2 theta'' = -m g l
// sin(theta); the inertia I = m l^2 is a derived parameter. Outputs: the bob's position, the
// total energy and the acceleration (which reads q'').
inline MultibodyEquations simple_pendulum(double m = 1.3, double l = 0.7, double g = 9.81) {
  MultibodyEquations eq;
  eq.model_name = "pendulum";
  eq.time = GiNaC::symbol("t");
  detail::add_parameter(eq, "m", m);
  detail::add_parameter(eq, "l", l);
  detail::add_parameter(eq, "g", g);
  GiNaC::symbol I("I");
  eq.derived.emplace_back(I, eq.parameters[0] * GiNaC::pow(eq.parameters[1], 2));
  detail::add_coordinates(eq, {"theta"}, {true});
  const GiNaC::ex M = eq.parameters[0], L = eq.parameters[1], G = eq.parameters[2], th = eq.q[0], w = eq.qd[0];
  eq.M = GiNaC::matrix{{I}};
  eq.f = GiNaC::matrix{{-M * G * L * GiNaC::sin(th)}};
  eq.outputs = {{"bob.x", L * GiNaC::sin(th)},
                {"bob.y", -L * GiNaC::cos(th)},
                {"energy.total", GiNaC::numeric(1, 2) * I * w * w - M * G * L * GiNaC::cos(th)},
                {"theta''", eq.qdd[0]}};
  return eq;
}

// Two point masses on massless rods, absolute angles from the downward vertical.
inline MultibodyEquations double_pendulum() {
  MultibodyEquations eq;
  eq.model_name = "double_pendulum";
  eq.time = GiNaC::symbol("t");
  for (auto [n, v] : {std::pair{"m1", 1.2}, std::pair{"m2", 0.8}, std::pair{"l1", 0.9}, std::pair{"l2", 0.6}, std::pair{"g", 9.81}})
    detail::add_parameter(eq, n, v);
  detail::add_coordinates(eq, {"theta1", "theta2"}, {true, true});
  const GiNaC::ex m1 = eq.parameters[0], m2 = eq.parameters[1], l1 = eq.parameters[2], l2 = eq.parameters[3], g = eq.parameters[4];
  const GiNaC::ex t1 = eq.q[0], t2 = eq.q[1], w1 = eq.qd[0], w2 = eq.qd[1];
  const GiNaC::ex c12 = m2 * l1 * l2 * GiNaC::cos(t1 - t2);
  eq.M = GiNaC::matrix{{(m1 + m2) * l1 * l1, c12}, {c12, m2 * l2 * l2}};
  eq.f = GiNaC::matrix{{-m2 * l1 * l2 * w2 * w2 * GiNaC::sin(t1 - t2) - (m1 + m2) * g * l1 * GiNaC::sin(t1)},
                       {m2 * l1 * l2 * w1 * w1 * GiNaC::sin(t1 - t2) - m2 * g * l2 * GiNaC::sin(t2)}};
  const GiNaC::ex T = GiNaC::numeric(1, 2) * (m1 + m2) * l1 * l1 * w1 * w1 + c12 * w1 * w2 + GiNaC::numeric(1, 2) * m2 * l2 * l2 * w2 * w2;
  const GiNaC::ex V = -(m1 + m2) * g * l1 * GiNaC::cos(t1) - m2 * g * l2 * GiNaC::cos(t2);
  eq.outputs = {{"energy.kinetic", T}, {"energy.potential", V}, {"energy.total", T + V}};
  return eq;
}

// A cart (mass mc, position x, driven by the force input F) with a pendulum (m, l, theta from
// the downward vertical).
inline MultibodyEquations pendulum_on_cart() {
  MultibodyEquations eq;
  eq.model_name = "cart_pendulum";
  eq.time = GiNaC::symbol("t");
  for (auto [n, v] : {std::pair{"mc", 2.0}, std::pair{"m", 0.5}, std::pair{"l", 0.8}, std::pair{"g", 9.81}}) detail::add_parameter(eq, n, v);
  detail::add_coordinates(eq, {"x", "theta"}, {false, true});
  eq.inputs.emplace_back("F");
  eq.input_names.push_back("F");
  const GiNaC::ex mc = eq.parameters[0], m = eq.parameters[1], l = eq.parameters[2], g = eq.parameters[3];
  const GiNaC::ex th = eq.q[1], w = eq.qd[1], F = eq.inputs[0];
  eq.M = GiNaC::matrix{{mc + m, m * l * GiNaC::cos(th)}, {m * l * GiNaC::cos(th), m * l * l}};
  eq.f = GiNaC::matrix{{F + m * l * w * w * GiNaC::sin(th)}, {-m * g * l * GiNaC::sin(th)}};
  eq.outputs = {{"bob.x", eq.q[0] + l * GiNaC::sin(th)}, {"bob.y", -l * GiNaC::cos(th)}};
  return eq;
}

// SymPy's n_link_pendulum_on_cart: a cart m0 on a rail along X driven by F, n massless links
// (l_i = 0.5) with point bobs (m_i = 1), absolute angles from the downward vertical, gravity
// 9.81 along -Y. With mu_ij = sum_{k >= max(i, j)} m_k (links numbered from 1):
//   M_00 = m0 + sum m, M_0i = mu_ii l_i cos(th_i), M_ij = mu_ij l_i l_j cos(th_i - th_j),
//   f_0 = F + sum_i mu_ii l_i sin(th_i) th_i'^2,
//   f_i = -sum_j mu_ij l_i l_j sin(th_i - th_j) th_j'^2 - mu_ii g l_i sin(th_i).
inline MultibodyEquations n_link_pendulum_on_cart(int n) {
  MultibodyEquations eq;
  eq.model_name = fmt::format("pendulum_cart_{}", n);
  eq.time = GiNaC::symbol("t");
  detail::add_parameter(eq, "m0", 2.0);
  for (int i = 1; i <= n; ++i) detail::add_parameter(eq, fmt::format("m{}", i), 1.0);
  for (int i = 1; i <= n; ++i) detail::add_parameter(eq, fmt::format("l{}", i), 0.5);
  detail::add_parameter(eq, "g", 9.81);
  std::vector<std::string> names{"x"};
  std::vector<bool> angle{false};
  for (int i = 1; i <= n; ++i) names.push_back(fmt::format("theta{}", i)), angle.push_back(true);
  detail::add_coordinates(eq, names, angle);
  eq.inputs.emplace_back("F");
  eq.input_names.push_back("F");
  auto m = [&](int i) -> GiNaC::ex { return eq.parameters[static_cast<size_t>(i)]; };
  auto l = [&](int i) -> GiNaC::ex { return eq.parameters[static_cast<size_t>(n + i)]; };
  const GiNaC::ex g = eq.parameters[static_cast<size_t>(2 * n + 1)];
  auto mu = [&](int i, int j) {
    GiNaC::ex s = 0;
    for (int k = std::max(i, j); k <= n; ++k) s += m(k);
    return s;
  };
  auto th = [&](int i) -> GiNaC::ex { return eq.q[static_cast<size_t>(i)]; };
  auto w = [&](int i) -> GiNaC::ex { return eq.qd[static_cast<size_t>(i)]; };
  const unsigned N = static_cast<unsigned>(n + 1);
  eq.M = GiNaC::matrix(N, N);
  eq.f = GiNaC::matrix(N, 1);
  eq.M(0, 0) = m(0) + mu(1, 1);
  GiNaC::ex f0 = eq.inputs[0];
  for (int i = 1; i <= n; ++i) {
    eq.M(0, static_cast<unsigned>(i)) = eq.M(static_cast<unsigned>(i), 0) = mu(i, i) * l(i) * GiNaC::cos(th(i));
    f0 += mu(i, i) * l(i) * GiNaC::sin(th(i)) * w(i) * w(i);
    GiNaC::ex fi = -mu(i, i) * g * l(i) * GiNaC::sin(th(i));
    for (int j = 1; j <= n; ++j) {
      eq.M(static_cast<unsigned>(i), static_cast<unsigned>(j)) = mu(i, j) * l(i) * l(j) * GiNaC::cos(th(i) - th(j));
      if (j != i) fi -= mu(i, j) * l(i) * l(j) * GiNaC::sin(th(i) - th(j)) * w(j) * w(j);
    }
    eq.f(static_cast<unsigned>(i), 0) = fi;
  }
  eq.f(0, 0) = f0;
  return eq;
}

}  // namespace eomc::test
