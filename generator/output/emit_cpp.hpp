// Emission of specialized C++ for a model: parameters, constant setup, sparse RHS, outputs.
#pragma once

#include <string>
#include <vector>

#include "derive/pipeline.hpp"
#include "eomc/expression_program.hpp"

namespace eomc {

struct EmittedFile {
  std::string name;  // file name inside the output directory
  std::string text;
};

// The header and source of a model's solver, depending only on the runtime (no GiNaC).
// Deterministic: the same model file and generator give the same bytes. `banner_path` is the
// model file as the banner names it; `model_bytes` are hashed into the banner. Every emitted
// identifier is validated; a name that is not a plain C++ identifier is a ModelError.
std::vector<EmittedFile> emit_model(const Derivation& d, const std::string& banner_path, const std::string& model_bytes);

// The system a solver is emitted for: the derivation's own (a linear model, or a nonlinear one
// linearized about its equilibrium), or the routes' own system of a model with force laws, whose
// inputs go on past [y; y'; F] with the weight and the tensions (emit_force_laws).
struct EmittedSystem {
  const Model* model;
  const SymbolTable* symbols;
  const LinearSystem& lagrange;
  const NewtonEulerResult& newton;
  const SolvedSystem& solved;
};
EmittedSystem linear_system_of(const Derivation& d);
std::vector<EmittedFile> emit_model(const EmittedSystem& d, const std::string& banner_path, const std::string& model_bytes);

// Writes files into `dir` (created if needed) through temporaries and renames, skipping files
// whose content is unchanged (so that build systems see no change). Returns how many changed.
int write_if_changed(const std::string& dir, const std::vector<EmittedFile>& files);

// Pieces every emitter writes alike: any text as a C++ string literal (everything but safe
// characters octal-escaped), and a program instruction as "{Op::name, value, arity}" (emitted
// code says `using eomc::rt::Op;`).
std::string emitted_string_literal(const std::string& s);
std::string emitted_instruction(const rt::Instruction& ins);

// FNV-1a 64-bit hash, as 16 hex digits.
std::string fnv1a64(const std::string& bytes);

}  // namespace eomc
