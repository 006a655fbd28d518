// Renderings of the derived equations for people (listing, LaTeX, Markdown) and programs (JSON).
#include "output/print_equations.hpp"

#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "output/canonical_order.hpp"

namespace eomc {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

struct NamedMatrix {
  const char* name;
  const char* tex;
  const char* meaning;
  const GiNaC::matrix* m;
  const std::vector<std::string>* cols;
  const char* col_suffix;  // "" or "'" for rates
};

std::vector<NamedMatrix> matrices_of(const LinearSystem& sys) {
  return {{"M", "M", "mass matrix (coefficients of q'')", &sys.M, &sys.coordinates, ""},
          {"C", "C", "damping matrix (coefficients of q')", &sys.C, &sys.coordinates, ""},
          {"K", "K", "stiffness matrix (coefficients of q)", &sys.K, &sys.coordinates, ""},
          {"B_y", "B_{y}", "road input matrix (coefficients of y on the right-hand side)", &sys.B_road, &sys.road_inputs, ""},
          {"B_ydot", "B_{\\dot y}", "road rate matrix (coefficients of y' on the right-hand side)", &sys.B_road_rate, &sys.road_inputs, "'"},
          {"B_F", "B_{F}", "load matrix (coefficients of F on the right-hand side)", &sys.B_load, &sys.load_inputs, ""}};
}

}  // namespace

// In canonical order (canonical_order.hpp), never in GiNaC's hash order.
std::string latex(const GiNaC::ex& e) { return canonical_latex(e); }

std::string plain(const GiNaC::ex& e) { return canonical_text(e); }

std::string tex_name(const std::string& name) {
  std::string out;
  for (char c : name) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}

std::string json_matrix(const GiNaC::matrix& m, const std::string& indent) {
  std::string out = "[";
  for (unsigned i = 0; i < m.rows(); ++i) {
    out += i ? ",\n" + indent + " [" : "[";
    for (unsigned j = 0; j < m.cols(); ++j) {
      double v = to_double(m(i, j));
      // JSON has no NaN or Inf: an entry beyond a double's range is refused, never written.
      if (!std::isfinite(v)) throw ModelError({"json", 0, 0}, fmt::format("entry ({}, {}) is beyond the range of a double; no JSON written", i + 1, j + 1), exit_model_error);
      out += fmt::format("{}{}", j ? ", " : "", v);
    }
    out += "]";
  }
  return out + "]";
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string json_names(const std::vector<std::string>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + json_string(v[i]);
  return out + "]";
}

std::string listing_name_x(const std::string& c) { return upper(c); }
std::string listing_name_v(const std::string& c) { return "V" + upper(c); }
std::string listing_name_a(const std::string& c) { return "A" + upper(c); }
std::string listing_name_input(const std::string& in) { return upper(in); }
std::string listing_name_input_rate(const std::string& in) {
  std::string u = upper(in);
  size_t i = 0;
  while (i < u.size() && std::isalpha(static_cast<unsigned char>(u[i]))) ++i;
  return u.substr(0, i) + "D" + u.substr(i);
}

namespace {

// Rows "HEADING i" / "1.0 LABEL =+(coef)NAME ..." over the columns of G in the thesis's order.
std::string listing(const SolvedSystem& s, const GiNaC::matrix& rows, const std::vector<std::string>& labels,
                    const std::vector<std::string>& headings) {
  const size_t n = s.n(), ny = s.road_inputs.size(), nf = s.load_inputs.size();
  // Columns in the order of the thesis's Table II/IV: X, VX, loads, Y, YD.
  std::vector<std::pair<size_t, std::string>> columns;
  for (size_t j = 0; j < n; ++j) columns.emplace_back(s.col_x(j), listing_name_x(s.coordinates[j]));
  for (size_t j = 0; j < n; ++j) columns.emplace_back(s.col_v(j), listing_name_v(s.coordinates[j]));
  for (size_t k = 0; k < nf; ++k) columns.emplace_back(s.col_load(k), listing_name_input(s.load_inputs[k]));
  for (size_t k = 0; k < ny; ++k) columns.emplace_back(s.col_y(k), listing_name_input(s.road_inputs[k]));
  for (size_t k = 0; k < ny; ++k) columns.emplace_back(s.col_ydot(k), listing_name_input_rate(s.road_inputs[k]));

  std::string out;
  for (size_t i = 0; i < labels.size(); ++i) {
    out += headings[i] + "\n";
    std::string line = fmt::format("1.0 {} =", labels[i]);
    int on_line = 0;
    for (const auto& [col, name] : columns) {
      double g = to_double(rows(i, col));
      if (std::fabs(g) <= 0.0001) continue;  // the thesis's print threshold (TRB card 583)
      if (on_line == 3) {
        out += line + "\n";
        line = "         ";
        on_line = 0;
      }
      line += fmt::format("{}+({:.4f}){}", on_line ? " " : "", g, name);
      ++on_line;
    }
    out += line + "\n\n";
  }
  return out;
}

}  // namespace

std::string appendix_c_listing(const SolvedSystem& s) {
  std::vector<std::string> labels, headings;
  for (size_t i = 0; i < s.n(); ++i) {
    labels.push_back(listing_name_a(s.coordinates[i]));
    headings.push_back(fmt::format("EQUATION {}", i + 1));
  }
  return listing(s, s.G, labels, headings);
}

std::string interaction_listing(const SolvedSystem& s, const std::vector<std::string>& names, const GiNaC::matrix& Z) {
  std::vector<std::string> headings;
  for (size_t i = 0; i < names.size(); ++i) headings.push_back(fmt::format("FORCE {}", i + 1));
  return listing(s, Z, names, headings);
}

namespace {

// "K(\mathrm{zs},\,\mathrm{zu}) &= -\mathit{ks} \\": one nonzero entry as an align row.
std::string latex_entry_line(const NamedMatrix& nm, const LinearSystem& sys, unsigned i, unsigned j, const GiNaC::ex& e) {
  return fmt::format("{}(\\mathrm{{{}}},\\,\\mathrm{{{}}}{}) &= {} \\\\\n", nm.tex, tex_name(sys.coordinates[i]), tex_name((*nm.cols)[j]),
                     nm.col_suffix, latex(e));
}

}  // namespace

std::string latex_matrices(const Model& model, const LinearSystem& sys, const BondReduction* bonds) {
  std::string out = "% Generated by eomc: equations of motion, " + sys.route + " route.\n";
  out += "\\documentclass{article}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n\\begin{document}\n";
  out += fmt::format("\\section*{{Equations of motion of \\texttt{{{}}}}}\n", tex_name(model.name));
  if (!model.title.empty()) out += tex_name(model.title) + "\n\n";
  out += "$M\\ddot q + C\\dot q + K q = B_{y}\\, y + B_{\\dot y}\\, \\dot y + B_{F} F$; nonzero entries, "
         "the row is the equation of the coordinate.\n";
  for (const auto& nm : matrices_of(sys)) {
    out += fmt::format("\\paragraph{{${}$: {}}}\n", nm.tex, nm.meaning);
    std::string body;
    for_each_nonzero(*nm.m, [&](unsigned i, unsigned j, const GiNaC::ex& e) {
      body += latex_entry_line(nm, sys, i, j, e);
    });
    out += body.empty() ? "All entries are zero.\n" : "\\begin{align*}\n" + body + "\\end{align*}\n";
  }
  if (bonds) out += latex_bonds(*bonds);
  return out + "\\end{document}\n";
}

std::string latex_display(const LinearSystem& sys, unsigned dense_limit) {
  auto names = [](const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ",\\, " : "") + fmt::format("\\mathrm{{{}}}", tex_name(v[i]));
    return "(" + s + ")";
  };
  std::string out = "$$\\begin{aligned}\n";
  out += fmt::format("&M\\ddot q + C\\dot q + K q = B_{{y}}\\, y + B_{{\\dot y}}\\, \\dot y + B_{{F}} F,\\quad q = {}", names(sys.coordinates));
  if (!sys.road_inputs.empty()) out += ",\\ y = " + names(sys.road_inputs);
  if (!sys.load_inputs.empty()) out += ",\\ F = " + names(sys.load_inputs);
  out += " \\\\\n";
  for (const auto& nm : matrices_of(sys)) {
    const GiNaC::matrix& m = *nm.m;
    if (m.cols() == 0) continue;  // no such inputs
    if (m.rows() <= dense_limit && m.cols() <= dense_limit) {
      std::string rows;
      for (unsigned i = 0; i < m.rows(); ++i) {
        for (unsigned j = 0; j < m.cols(); ++j) rows += (j ? " & " : "") + latex(m(i, j));
        rows += i + 1 < m.rows() ? " \\\\ " : "";
      }
      out += fmt::format("{} &= \\begin{{bmatrix}} {} \\end{{bmatrix}} \\\\\n", nm.tex, rows);
      continue;
    }
    bool any = false;
    for_each_nonzero(m, [&](unsigned i, unsigned j, const GiNaC::ex& e) {
      any = true;
      out += latex_entry_line(nm, sys, i, j, e);
    });
    if (!any) out += fmt::format("{} &= 0 \\\\\n", nm.tex);
  }
  return out + "\\end{aligned}$$";
}

std::string markdown_matrices(const Model& model, const LinearSystem& sys, const GiNaC::exmap& values, const BondReduction* bonds) {
  std::string out = fmt::format("# Equations of motion of {}\n\n", model.name);
  if (!model.title.empty()) out += model.title + "\n\n";
  out += fmt::format("Derived by eomc ({} route) from `{}`: M q'' + C q' + K q = B_y y + B_ydot y' + B_F F.\n", sys.route, model.file);
  out += "Nonzero entries (symbolic, and the value at the model's parameters); the row is the equation of the coordinate.\n\n";
  for (const auto& nm : matrices_of(sys)) {
    out += fmt::format("## {}: {}\n\n", nm.name, nm.meaning);
    std::string rows;
    for_each_nonzero(*nm.m, [&](unsigned i, unsigned j, const GiNaC::ex& e) {
      rows += fmt::format("| {} | {}{} | `{}` | {:.6g} |\n", sys.coordinates[i], (*nm.cols)[j], nm.col_suffix, plain(e),
                          to_double(e.subs(values)));
    });
    out += rows.empty() ? "All entries are zero.\n\n" : "| row | column | entry | value |\n|---|---|---|---|\n" + rows + "\n";
  }
  if (bonds) out += markdown_bonds(*bonds);
  return out;
}

namespace {

// Names of G's columns [q; q'; y; y'; F] as the JSON documents give them.
std::vector<std::string> json_solved_columns(const SolvedSystem& s) {
  const size_t n = s.n(), ny = s.road_inputs.size(), nf = s.load_inputs.size();
  std::vector<std::string> g_cols(2 * n + 2 * ny + nf);
  for (size_t j = 0; j < n; ++j) {
    g_cols[s.col_x(j)] = s.coordinates[j];
    g_cols[s.col_v(j)] = s.coordinates[j] + "_dot";
  }
  for (size_t k = 0; k < ny; ++k) {
    g_cols[s.col_y(k)] = s.road_inputs[k];
    g_cols[s.col_ydot(k)] = s.road_inputs[k] + "_dot";
  }
  for (size_t k = 0; k < nf; ++k) g_cols[s.col_load(k)] = s.load_inputs[k];
  return g_cols;
}

std::string json_header(const Model& model) {
  return fmt::format("  \"model\": {},\n  \"file\": {},\n  \"units\": {},\n", json_string(model.name), json_string(model.file),
                     json_string(model.units));
}

}  // namespace

std::string json_interactions(const Model& model, const SolvedSystem& s, const std::vector<std::string>& names, const GiNaC::matrix& Z) {
  std::string out = "{\n" + json_header(model);
  out += "  \"equation\": \"forces = Z [q; q'; y; y'; F]\",\n";
  out += fmt::format("  \"forces\": {{\n    \"rows\": {},\n    \"columns\": {},\n    \"values\": {}\n  }}\n", json_names(names),
                     json_names(json_solved_columns(s)), json_matrix(Z, "              "));
  return out + "}\n";
}

std::string json_matrices(const Model& model, const SolvedSystem& s, const BondReduction* bonds) {
  std::vector<std::string> g_cols = json_solved_columns(s);
  std::vector<std::string> g_rows;
  for (const auto& c : s.coordinates) g_rows.push_back(c + "_ddot");
  std::string out = "{\n";
  out += json_header(model);
  out += "  \"equation\": \"M q'' + C q' + K q = B_road y + B_road_rate y' + B_load F; q'' = G [q; q'; y; y'; F]\",\n";
  out += fmt::format("  \"coordinates\": {},\n  \"road_inputs\": {},\n  \"load_inputs\": {},\n", json_names(s.coordinates), json_names(s.road_inputs), json_names(s.load_inputs));
  auto block = [&](const char* name, const GiNaC::matrix& m, const std::vector<std::string>& rows, const std::vector<std::string>& cols, bool last) {
    out += fmt::format("  {}: {{\n    \"rows\": {},\n    \"columns\": {},\n    \"values\": {}\n  }}{}\n", json_string(name), json_names(rows), json_names(cols), json_matrix(m, "              "), last ? "" : ",");
  };
  block("M", s.M, s.coordinates, s.coordinates, false);
  block("C", s.C, s.coordinates, s.coordinates, false);
  block("K", s.K, s.coordinates, s.coordinates, false);
  block("B_road", s.B_road, s.coordinates, s.road_inputs, false);
  block("B_road_rate", s.B_road_rate, s.coordinates, s.road_inputs, false);
  block("B_load", s.B_load, s.coordinates, s.load_inputs, false);
  block("G", s.G, g_rows, g_cols, !bonds);
  if (bonds) out += json_bonds(*bonds);
  return out + "}\n";
}

}  // namespace eomc
