// Whole-file reading and atomic writing shared by the loaders and the commands.
#include "output_files.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "model_error.hpp"

namespace eomc {

std::optional<std::string> read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw ModelError({path.string(), 0, 0}, "cannot create the output directory: " + ec.message(), exit_io_error);
  std::filesystem::path tmp = path;
  tmp += ".eomc-tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f.flush()) {
      std::remove(tmp.c_str());
      throw ModelError({path.string(), 0, 0}, "cannot write the output file", exit_io_error);
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw ModelError({path.string(), 0, 0}, "cannot write the output file: " + ec.message(), exit_io_error);
  }
}

}  // namespace eomc
