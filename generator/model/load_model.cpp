// TOML model file -> model IR. Structure and references are checked here; expressions later.
// The builder reads the file's tables in order, one step each: the symbol tables
// (read_symbol_tables.cpp), bodies, elements, then connections, loads and bonds.
#include "model/load_model.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "model/model_error.hpp"
#include "model/source_file.hpp"
#include "model/model_builder.hpp"
#include "model/toml_reader.hpp"

namespace eomc {

const Body* Model::find_body(const std::string& n) const {
  for (const auto& b : bodies)
    if (b.name == n) return &b;
  return nullptr;
}

const Point* Model::find_point(const PointRef& ref) const {
  const Body* b = find_body(ref.body);
  if (!b) return nullptr;
  for (const auto& p : b->points)
    if (p.name == ref.point) return &p;
  return nullptr;
}

namespace detail {

bool valid_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// Names that would collide with eomc's own generated names or GiNaC's functions.
bool reserved_name(const std::string& s) {
  static const std::set<std::string> words = {
      "ground", "t", "pi", "Pi", "I", "sin", "cos", "tan", "exp", "log", "sqrt", "pow", "abs",
      "sinh", "cosh", "tanh", "asin", "acos", "atan", "besselI0", "besselI1", "Euler", "Catalan",
      "alignas", "alignof", "and", "auto", "bool", "break", "case", "catch", "char", "class",
      "const", "continue", "default", "delete", "do", "double", "else", "enum", "explicit",
      "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int", "long",
      "namespace", "new", "not", "nullptr", "operator", "or", "private", "protected", "public",
      "register", "return", "short", "signed", "sizeof", "static", "struct", "switch",
      "template", "this", "throw", "true", "try", "typedef", "union", "unsigned", "using",
      "virtual", "void", "volatile", "while", "xor"};
  return words.count(s) > 0 || s.ends_with("_dot") || s.ends_with("_ddot");
}

// Counts beyond the stated limits (load_model.hpp) are refused at the first item too many.
template <class Item>
void require_at_most(const std::vector<Item>& items, size_t limit, const char* what) {
  if (items.size() > limit)
    throw ModelError(items[limit].loc, fmt::format("the model has {} {}; at most {} are supported", items.size(), what, limit));
}

void require_counts_within_limits(const Model& m) {
  require_at_most(m.coordinates, max_model_coordinates, "coordinates");
  require_at_most(m.parameters, max_model_items, "parameters");
  require_at_most(m.derived, max_model_items, "derived parameters");
  require_at_most(m.inputs, max_model_items, "inputs");
  require_at_most(m.bodies, max_model_items, "bodies");
  require_at_most(m.elements, max_model_items, "elements");
  require_at_most(m.connections, max_model_items, "connections");
  require_at_most(m.loads, max_model_items, "loads");
}

ModelBuilder::ModelBuilder(const toml::table& doc, const std::string& file, int depth) : doc_(doc), r_(file), depth_(depth) {
  m_.file = file;
}

Model ModelBuilder::build() {
  r_.only_keys(doc_, {"model", "parameters", "derived", "coordinates", "inputs", "bodies",
                      "elements", "connections", "loads", "bonds", "amend", "ground", "joints"},
               "the model file");
  read_header();
  read_parameters();
  read_derived();
  read_coordinates();
  read_inputs();
  read_ground();
  read_bodies();
  read_elements();
  read_connections();
  read_joints();
  read_loads();
  read_bonds();
  read_amendments();
  check_switches();
  return std::move(m_);
}

// [model] extends = "base.toml": the base model's items first, with their own locations; this
// file's names share the base's name space, and its [parameters] may give base parameters new
// values. A chain of extensions is limited (and a cycle is one).
void ModelBuilder::extend(const std::string& base_text, const SourceLoc& at) {
  namespace fs = std::filesystem;
  fs::path base = fs::path(m_.file).parent_path() / base_text;
  if (depth_ >= max_extends_depth)
    r_.fail(at, fmt::format("'extends' nests more than {} files deep (a cycle?)", max_extends_depth));
  // A model file may name any path: only a regular file of a model's size is read (never a
  // device or a pipe that would not end).
  std::error_code ec;
  if (!fs::is_regular_file(base, ec))
    r_.fail(at, fmt::format("'{}' that this model extends is not a model file (no such regular file)", base.string()));
  if (fs::file_size(base, ec) > max_model_file_bytes)
    r_.fail(at, fmt::format("'{}' that this model extends is larger than {} bytes", base.string(), max_model_file_bytes));
  std::optional<std::string> text = read_whole_file(base.string());
  if (!text) r_.fail(at, fmt::format("cannot open the model file '{}' that this one extends", base.string()));
  toml::table doc = parse_toml_document(*text, base.string());
  Model b = ModelBuilder(doc, base.string(), depth_ + 1).build();
  b.source_text = *text;
  std::string file = m_.file;
  m_ = std::move(b);
  m_.extends = base.string();
  m_.file = file;
  for (const auto& p : m_.parameters) symbols_.emplace(p.name, p.loc);
  for (const auto& d : m_.derived) symbols_.emplace(d.name, d.loc);
  for (const auto& c : m_.coordinates) symbols_.emplace(c.name, c.loc);
  for (const auto& i : m_.inputs) symbols_.emplace(i.name, i.loc);
}

// Whole-file errors (a missing table) point at the file's first line.
SourceLoc ModelBuilder::file_loc() const { return {m_.file, 1, 1}; }

// Every name of parameters, coordinates and inputs shares one namespace (the symbol table).
void ModelBuilder::claim_symbol(const std::string& name, const SourceLoc& at, const char* what) {
  if (!valid_name(name))
    r_.fail(at, fmt::format("invalid {} name '{}' (letters, digits and '_', starting with a letter)", what, name));
  if (reserved_name(name))
    r_.fail(at, fmt::format("{} name '{}' is reserved", what, name));
  auto [it, fresh] = symbols_.emplace(name, at);
  if (!fresh)
    r_.fail(at, fmt::format("duplicate name '{}': already defined at line {}", name, it->second.line));
}

void ModelBuilder::read_header() {
  const toml::node* n = doc_.get("model");
  if (!n) r_.fail(file_loc(), "missing [model] table");
  const auto& t = r_.table_of(*n, "[model]");
  r_.only_keys(t, {"name", "title", "units", "length_unit", "extends", "gravity", "motion", "plane"}, "[model]");
  if (const toml::node* ex = t.get("extends")) extend(r_.string_of(*ex, "[model] extends"), r_.loc(*ex));
  m_.name = r_.string_of(r_.need(t, "name", "[model]", r_.loc(*n)), "model name");
  if (const toml::node* g = t.get("gravity")) m_.gravity = r_.vec3_of(*g, "[model] gravity");
  if (!valid_name(m_.name) || reserved_name(m_.name))
    r_.fail(r_.loc(*t.get("name")), fmt::format("invalid model name '{}'", m_.name));
  if (t.get("title")) m_.title = r_.opt_string(t, "title", "[model]");
  if (t.get("units")) m_.units = r_.opt_string(t, "units", "[model]");
  if (t.get("length_unit")) m_.length_unit = r_.opt_string(t, "length_unit", "[model]");
  read_motion(t);
  if (const toml::node* lu = t.get("length_unit")) {
    static const char* known[] = {"m", "cm", "mm", "ft", "in"};
    if (std::find(std::begin(known), std::end(known), m_.length_unit) == std::end(known))
      r_.fail(r_.loc(*lu), fmt::format("unknown length_unit '{}' (m, cm, mm, ft, in)", m_.length_unit));
  }
}

const toml::array* ModelBuilder::array_of_tables(const char* key) const { return r_.array_of_tables(doc_, key); }

}  // namespace detail

void require_toml_within_limits(const std::string& text, const std::string& path) {
  if (text.size() > max_model_file_bytes)
    throw ModelError({path, 1, 1}, fmt::format("the file is {} bytes long; a model or scenario file may have at most {}", text.size(),
                                               max_model_file_bytes));
  // toml++ limits nested arrays and inline tables (256) but not dotted keys (a.b.c...), whose
  // depth it recurses on: count the dots of each run of key characters outside strings and comments.
  int line = 1, column = 1, dots = 0, run_line = 1, run_column = 1;
  for (size_t i = 0; i < text.size(); ++i, ++column) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      column = 0;
      dots = 0;
      continue;
    }
    if (c == '#') {  // a comment to the end of the line
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i, ++column;
      continue;
    }
    if (c == '"' || c == '\'') {  // a string (triple-quoted ones too), escapes in basic strings
      bool triple = text.compare(i, 3, std::string(3, c)) == 0;
      size_t j = i + (triple ? 3 : 1);
      while (j < text.size()) {
        if (c == '"' && text[j] == '\\') {
          j += 2;
          continue;
        }
        if (triple ? text.compare(j, 3, std::string(3, c)) == 0 : text[j] == c) break;
        if (!triple && text[j] == '\n') break;
        ++j;
      }
      j += triple ? 3 : 1;
      for (size_t k = i; k < j && k < text.size(); ++k)
        if (text[k] == '\n') ++line, column = 0;
      column += static_cast<int>(j - i) - 1;
      i = j - 1;
      dots = 0;
      continue;
    }
    bool key_char = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ' ' || c == '\t';
    if (c == '.') {
      if (dots++ == 0) run_line = line, run_column = column;
      if (dots + 1 > max_dotted_key_parts)  // parts = dots + 1
        throw ModelError({path, run_line, run_column}, fmt::format("a dotted key of more than {} parts", max_dotted_key_parts));
    } else if (!key_char) {
      dots = 0;
    }
  }
}

toml::table parse_toml_document(const std::string& text, const std::string& path) {
  require_toml_within_limits(text, path);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    SourceLoc l{path, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)};
    throw ModelError(l, fmt::format("malformed TOML: {}", e.description()));
  }
}

Model load_model_from_string(const std::string& text, const std::string& path) {
  toml::table doc = parse_toml_document(text, path);
  Model m = detail::ModelBuilder(doc, path).build();
  detail::require_counts_within_limits(m);
  // An extension's bytes follow its base's: both are hashed into emitted code.
  m.source_text = m.extends.empty() ? text : m.source_text + "\n" + text;
  return m;
}

Model load_model(const std::string& path) {
  std::optional<std::string> text = read_whole_file(path);
  if (!text) throw ModelError({path, 0, 0}, "cannot open the model file", exit_io_error);
  return load_model_from_string(*text, path);
}

}  // namespace eomc
