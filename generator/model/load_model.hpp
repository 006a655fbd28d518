// Loading a model file (TOML) into the plain-data model IR; format in docs/model-format.md.
#pragma once

#include <cstddef>
#include <string>

#include <toml++/toml.h>

#include "model/model_ir.hpp"

namespace eomc {

// Limits on a model file (docs/model-format.md, "Limits"); beyond them the loader refuses it
// with a located error before any derivation. Expressions have their own (expression_parser.hpp).
inline constexpr size_t max_model_file_bytes = 4u << 20;  // 4 MiB
inline constexpr size_t max_model_coordinates = 1000;
inline constexpr size_t max_model_items = 10000;          // bodies, elements, parameters, ... each
inline constexpr int max_dotted_key_parts = 64;           // a.b.c = ... (toml++ recurses on them)
inline constexpr int max_extends_depth = 8;              // [model] extends chains

// The file-level limits of a model or scenario file (size, dotted-key depth), checked before
// toml++ parses it; ModelError at the culprit.
void require_toml_within_limits(const std::string& text, const std::string& path);

// A model, scenario or road file's text as a TOML document: the limits above first, then a
// located "malformed TOML" error.
toml::table parse_toml_document(const std::string& text, const std::string& path);

// Reads and validates the structure of a model file. Throws ModelError (with file:line:col)
// for malformed TOML, unknown or missing keys, wrong types, duplicate names and bad references.
// Expressions are only captured here; symbols.hpp parses them.
Model load_model(const std::string& path);

// Same, from text already in memory (tests); `path` names it in diagnostics.
Model load_model_from_string(const std::string& text, const std::string& path);

}  // namespace eomc
