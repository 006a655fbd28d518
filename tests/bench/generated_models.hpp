// Generated models of any size for the scaling benchmark and its correctness test: TOML text,
// loaded with load_model_from_string, so the benchmark derives exactly what a user would write.
#pragma once

#include <string>
#include <utility>

#include <fmt/format.h>

namespace eomc::bench {

// A shear-frame chain along +X of n nodes (w<i> = deflection along Z, the nodes do not turn: the
// guides hold their rotations), node i held to node i-1 (ground for i = 1) by a beam section
// of length L clamped at both ends (12 EI/L^3 each; JG holds its torque, which no motion
// loads), and each node on a damped ground spring
// (k, c) along Z. The first node's spring is driven by the road input y, the last node carries
// the load F along Z. One coordinate per node, so N = 1000 is within the loader's limit.
inline std::string chain_model(int n) {
  std::string m = "[model]\nname = \"chain\"\n[parameters]\nm = 2.5\nEI = 3.0e4\nJG = 2.0e4\nL = 0.5\nk = 1200.0\nc = 3.5\n[coordinates]\n";
  for (int i = 1; i <= n; ++i) m += fmt::format("w{} = \"deflection Z at node {}\"\n", i, i);
  m += "[inputs]\ny = { kind = \"road\" }\nF = { kind = \"load\" }\n";
  for (int i = 1; i <= n; ++i)
    m += fmt::format("[[bodies]]\nname = \"node{}\"\nmass = \"m\"\ninertia = [0, 0, 0]\ntranslation = [0, 0, \"w{}\"]\n"
                     "rotation = [0, 0, 0]\npoints = {{ at = [0, 0, 0] }}\n",
                     i, i);
  for (int i = 1; i <= n; ++i) {
    m += fmt::format("[[elements]]\nname = \"section{}\"\nkind = \"beam\"\nroot = \"{}\"\ntip = \"node{}.at\"\naxis = \"+X\"\n"
                     "length = \"L\"\nEI = \"EI\"\nJG = \"JG\"\n",
                     i, i == 1 ? std::string("ground") : fmt::format("node{}.at", i - 1), i);
    m += fmt::format("[[elements]]\nname = \"support{}\"\nkind = \"spring\"\nends = [\"ground\", \"node{}.at\"]\ndirection = \"Z\"\n"
                     "stiffness = \"k\"\ndamping = \"c\"\n{}",
                     i, i, i == 1 ? "input = \"y\"\n" : "");
  }
  m += fmt::format("[[loads]]\nname = \"tip_load\"\npoint = \"node{}.at\"\nforce = [0, 0, \"F\"]\n", n);
  return m;
}

// The rows x cols shape of an n-node grid: the most nearly square one (100: 10 x 10, 300: 15 x 20).
inline std::pair<int, int> grid_shape(int n) {
  int rows = 1;
  for (int r = 1; r * r <= n; ++r)
    if (n % r == 0) rows = r;
  return {rows, n / rows};
}

// A rows x cols grid of n masses moving along Z (z<r>_<c>), each on a ground spring kg, and
// damped springs (k, c) along Z between neighbours in a row and in a column. The ground spring
// of the first node is driven by the road input y, the last node carries the load F.
inline std::string grid_model(int n) {
  const auto [rows, cols] = grid_shape(n);
  auto node = [](int r, int c) { return fmt::format("n{}_{}", r, c); };
  std::string m = "[model]\nname = \"grid\"\n[parameters]\nm = 1.5\nk = 800.0\nkg = 150.0\nc = 2.5\n[coordinates]\n";
  for (int r = 1; r <= rows; ++r)
    for (int c = 1; c <= cols; ++c) m += fmt::format("z{}_{} = \"deflection Z of node {}, {}\"\n", r, c, r, c);
  m += "[inputs]\ny = { kind = \"road\" }\nF = { kind = \"load\" }\n";
  for (int r = 1; r <= rows; ++r)
    for (int c = 1; c <= cols; ++c)
      m += fmt::format("[[bodies]]\nname = \"{}\"\nmass = \"m\"\ninertia = [0, 0, 0]\ntranslation = [0, 0, \"z{}_{}\"]\n"
                       "rotation = [0, 0, 0]\npoints = {{ at = [0, 0, 0] }}\n",
                       node(r, c), r, c);
  auto spring = [&](const std::string& name, const std::string& a, const std::string& b, const char* k, bool damped, bool driven) {
    m += fmt::format("[[elements]]\nname = \"{}\"\nkind = \"spring\"\nends = [\"{}\", \"{}\"]\ndirection = \"Z\"\nstiffness = \"{}\"\n{}{}",
                     name, a, b, k, damped ? "damping = \"c\"\n" : "", driven ? "input = \"y\"\n" : "");
  };
  for (int r = 1; r <= rows; ++r)
    for (int c = 1; c <= cols; ++c) {
      spring(fmt::format("ground{}_{}", r, c), "ground", node(r, c) + ".at", "kg", false, r == 1 && c == 1);
      if (c < cols) spring(fmt::format("row{}_{}", r, c), node(r, c) + ".at", node(r, c + 1) + ".at", "k", true, false);
      if (r < rows) spring(fmt::format("col{}_{}", r, c), node(r, c) + ".at", node(r + 1, c) + ".at", "k", true, false);
    }
  m += fmt::format("[[loads]]\nname = \"corner_load\"\npoint = \"{}.at\"\nforce = [0, 0, \"F\"]\n", node(rows, cols));
  return m;
}

}  // namespace eomc::bench
