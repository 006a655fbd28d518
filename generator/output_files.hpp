// Reading files whole, and writing them whole through a temporary and a rename, so that an
// interrupted or failed run leaves no half-written file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace eomc {

// The file's bytes, or nullopt when it cannot be opened.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

// Creates missing parent directories; throws ModelError (exit code 5) on failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace eomc
