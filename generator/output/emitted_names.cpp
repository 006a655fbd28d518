// The rule that turns model names into emitted C++ identifiers, and the collisions it refuses.
#include "output/emitted_names.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <string_view>

#include <fmt/format.h>

#include "model/model_error.hpp"

namespace eomc {

namespace {

// C++20 keywords and alternative tokens ([lex.key], [lex.digraph]), and identifiers with a
// special meaning that would still compile but mislead (final, override, import, module).
constexpr std::array<std::string_view, 101> kKeywords = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char", "char8_t",
    "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit", "const_cast", "continue",
    "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit",
    "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
    "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
    "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
    "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned",
    "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq", "final", "override", "import", "module",
    // Names the emitted code itself uses unqualified inside its namespace.
    "System", "NonlinearSystem", "Lanes", "std", "eomc"};

// Object-like and function-like macros of the C and C++ standard headers (and glibc's <math.h>
// constants, which g++ defines by default): a field or constant of that name would be expanded
// in an application that includes such a header first.
constexpr std::array<std::string_view, 76> kMacros = {
    "NULL", "EOF", "BUFSIZ", "FILENAME_MAX", "FOPEN_MAX", "TMP_MAX", "L_tmpnam", "SEEK_SET", "SEEK_CUR", "SEEK_END", "stdin",
    "stdout", "stderr", "errno", "EDOM", "ERANGE", "EILSEQ", "assert", "offsetof", "setjmp", "va_arg", "va_start", "va_end",
    "va_copy", "EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX", "MB_CUR_MAX", "CHAR_BIT", "CHAR_MIN", "CHAR_MAX", "INT_MIN",
    "INT_MAX", "LONG_MIN", "LONG_MAX", "UINT_MAX", "DBL_MAX", "DBL_MIN", "DBL_EPSILON", "FLT_MAX", "FLT_MIN", "FLT_EPSILON",
    "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "INFINITY", "NAN", "FP_NAN", "FP_INFINITE", "FP_ZERO", "FP_SUBNORMAL", "FP_NORMAL",
    "FP_ILOGB0", "FP_ILOGBNAN", "MATH_ERRNO", "MATH_ERREXCEPT", "math_errhandling", "M_E", "M_LOG2E", "M_LOG10E", "M_LN2",
    "M_LN10", "M_PI", "M_PI_2", "M_PI_4", "M_1_PI", "M_2_PI", "M_2_SQRTPI", "M_SQRT2", "M_SQRT1_2", "CLOCKS_PER_SEC",
    "SIGINT", "SIGTERM", "SIGABRT", "SIGSEGV", "SIGFPE"};

}  // namespace

bool is_reserved_in_emitted_code(const std::string& identifier) {
  return std::find(kKeywords.begin(), kKeywords.end(), identifier) != kKeywords.end() ||
         std::find(kMacros.begin(), kMacros.end(), identifier) != kMacros.end();
}

std::string emitted_identifier(const std::string& name, const std::vector<std::string>& also_reserved) {
  std::string id;
  for (unsigned char c : name) id += std::isalnum(c) || c == '_' ? static_cast<char>(c) : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "n_" + id;
  if (is_reserved_in_emitted_code(id) || std::find(also_reserved.begin(), also_reserved.end(), id) != also_reserved.end()) id += '_';
  return id;
}

std::vector<std::string> emitted_identifiers(const std::vector<std::string>& names, const std::string& scope, const std::vector<SourceLoc>& locs,
                                             const std::vector<std::string>& also_reserved) {
  std::vector<std::string> ids;
  std::map<std::string, const std::string*> seen;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const SourceLoc& loc = locs.size() == names.size() ? locs[i] : locs.at(0);
    ids.push_back(emitted_identifier(name, also_reserved));
    auto [it, fresh] = seen.emplace(ids.back(), &name);
    if (!fresh)
      throw ModelError(loc, fmt::format("{} '{}' and '{}' would both be the C++ name '{}' in the emitted solver; rename one", scope,
                                        *it->second, name, ids.back()));
  }
  return ids;
}

}  // namespace eomc
