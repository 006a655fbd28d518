// dlopen of emitted solvers compiled by the system compiler.
#include "analysis/compile_model.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "model/model_error.hpp"
#include "output/emit_cpp.hpp"
#include "output/emit_force_laws.hpp"
#include "output/emit_multibody.hpp"

namespace eomc {

namespace {

std::filesystem::path cache_dir() {
  if (const char* e = std::getenv("EOMC_CACHE_DIR"); e && *e) return e;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "eomc";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "eomc";
  return std::filesystem::temp_directory_path() / "eomc-cache";
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The runtime's headers: beside an installed eomc (<prefix>/bin/eomc, <prefix>/include/eomc/),
// else in the source tree the command was built from.
std::string runtime_include_dir() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path installed = exe.parent_path().parent_path() / EOMC_INSTALL_INCLUDE_DIR;
    if (std::filesystem::exists(installed / "eomc" / "generated_model.hpp", ec)) return installed.string();
  }
  return EOMC_RUNTIME_INCLUDE_DIR;
}

// The runtime's static library (position-independent; the emitted solver takes its state-space
// step from it): beside an installed eomc (<prefix>/lib/libeomc_runtime.a), else the build's.
std::string runtime_library() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path installed = exe.parent_path().parent_path() / EOMC_INSTALL_LIB_DIR / "libeomc_runtime.a";
    if (std::filesystem::exists(installed, ec)) return installed.string();
  }
  return EOMC_RUNTIME_LIBRARY;
}

}  // namespace

namespace {

// Compiles the emitted files into `lib` through a build directory of this process's own
// (dir/build-<pid>-<n>), so that two processes (or threads) building the same model at once
// never share a file; the finished library is renamed into place atomically (both builds are
// identical, the last rename wins). On failure the build directory stays for its compile.log.
void build_library(const std::vector<EmittedFile>& files, const std::filesystem::path& dir, const std::filesystem::path& lib,
                   const std::string& cxx, const std::string& flags, const std::string& model_path, const std::string& name,
                   std::ostream& log) {
  static std::atomic<unsigned> serial{0};
  std::filesystem::path build = dir / fmt::format("build-{}-{}", static_cast<long>(getpid()), serial++);
  std::error_code ec;
  std::filesystem::remove_all(build, ec);
  std::filesystem::create_directories(build, ec);
  if (ec) throw ModelError({build.string(), 0, 0}, "cannot create the compile cache: " + ec.message(), exit_io_error);
  write_if_changed(build.string(), files);
  std::filesystem::path tmp = build / lib.filename();
  // The runtime's state-space step (no decomposition is compiled in the emitted source) comes
  // from its static library, built position-independent.
  std::string cmd = fmt::format("{} {} -I{} {} {} -o {} 2> {}", cxx, flags, quote(build.string()), quote((build / files[1].name).string()),
                                quote(runtime_library()), quote(tmp.string()), quote((build / "compile.log").string()));
  log << "eomc: compiling the emitted solver of " << name << " (cached in " << dir.string() << ")\n";
  if (std::system(cmd.c_str()) != 0)
    throw ModelError({model_path, 0, 0}, fmt::format("compiling the emitted solver failed: {} (see {})", cmd, (build / "compile.log").string()),
                     exit_io_error);
  std::filesystem::rename(tmp, lib, ec);
  if (ec) throw ModelError({lib.string(), 0, 0}, "cannot store the compiled solver: " + ec.message(), exit_io_error);
  // The sources beside the library, for the record (each through its own temporary).
  for (const auto& f : files) std::filesystem::rename(build / f.name, dir / f.name, ec);
  std::filesystem::remove_all(build, ec);
}

// The library loaded and its factory found, or the reason it is unusable (dlerror).
struct Loaded {
  void* handle = nullptr;
  void* factory = nullptr;
  std::string error;
};

Loaded load_library(const std::filesystem::path& lib, const std::string& factory) {
  Loaded l;
  l.handle = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!l.handle) {
    const char* e = dlerror();
    l.error = e ? e : "dlopen failed";
    return l;
  }
  l.factory = dlsym(l.handle, factory.c_str());
  if (!l.factory) {
    dlclose(l.handle);
    l.handle = nullptr;
    l.error = "it has no factory " + factory;
  }
  return l;
}

// The emitted files compiled (or found in the cache) and loaded: the library and its factory.
Loaded compile_files(const std::vector<EmittedFile>& files, const std::string& name, const std::string& factory, const std::string& model_path,
                     std::ostream& log) {
  const char* cxx_env = std::getenv("CXX");
  std::string cxx = cxx_env && *cxx_env ? cxx_env : "c++";
  std::string flags = fmt::format("-std=c++20 -O2 -fPIC -shared -I{} -I{}", quote(runtime_include_dir()), quote(EOMC_EIGEN_INCLUDE_DIR));
  // The runtime library is linked into the solver: a rebuilt runtime (its size and time) is
  // another key, or a cached solver would keep the old runtime's code.
  std::error_code stat_error;
  const std::string runtime = runtime_library();
  const auto runtime_size = std::filesystem::file_size(runtime, stat_error);
  const auto runtime_time = std::filesystem::last_write_time(runtime, stat_error).time_since_epoch().count();
  std::string key = fnv1a64(files[0].text + files[1].text + cxx + flags + fmt::format("{}:{}:{}", runtime, runtime_size, runtime_time));
  std::filesystem::path dir = cache_dir() / (name + "-" + key);
  std::filesystem::path lib = dir / ("lib" + name + ".so");
  if (!std::filesystem::exists(lib)) build_library(files, dir, lib, cxx, flags, model_path, name, log);
  Loaded l = load_library(lib, factory);
  if (!l.handle) {
    // A corrupt cached library (truncated, overwritten, not a library): rebuilt once.
    log << "eomc: the cached solver " << lib.string() << " is unusable (" << l.error << "); rebuilding it\n";
    std::error_code ec;
    std::filesystem::remove(lib, ec);
    build_library(files, dir, lib, cxx, flags, model_path, name, log);
    l = load_library(lib, factory);
    if (!l.handle) throw ModelError({lib.string(), 0, 0}, fmt::format("cannot load the compiled solver: {}", l.error), exit_io_error);
  }
  return l;
}

}  // namespace

std::shared_ptr<rt::GeneratedModel> compile_and_load(const Derivation& d, const std::string& model_path,
                                                     const std::string& model_bytes, std::ostream& log) {
  const std::string& name = d.model->name;
  Loaded l = compile_files(emit_model(d, model_path, model_bytes), name, "eomc_create_" + name, model_path, log);
  rt::GeneratedModel* model = reinterpret_cast<rt::GeneratedModel* (*)()>(l.factory)();
  void* handle = l.handle;
  return std::shared_ptr<rt::GeneratedModel>(model, [handle](rt::GeneratedModel* m) {
    delete m;
    dlclose(handle);
  });
}

std::shared_ptr<rt::NonlinearModel> compile_and_load_nonlinear(const Derivation& d, const std::string& model_path, const std::string& model_bytes,
                                                               std::ostream& log) {
  const std::string& name = d.model->name;
  Loaded l = compile_files(emit_nonlinear_model(d, model_path, model_bytes), name, "eomc_create_nonlinear_" + name, model_path, log);
  rt::NonlinearModel* model = reinterpret_cast<rt::NonlinearModel* (*)()>(l.factory)();
  void* handle = l.handle;
  return std::shared_ptr<rt::NonlinearModel>(model, [handle](rt::NonlinearModel* m) {
    delete m;
    dlclose(handle);
  });
}

std::shared_ptr<rt::MultibodyModel> compile_and_load_multibody(const MultibodyEquations& eq, const std::string& model_path,
                                                               const std::string& model_bytes, std::ostream& log) {
  const std::string& name = eq.model_name;
  Loaded l = compile_files(emit_multibody(eq, model_path, model_bytes), name + "_multibody", "eomc_create_multibody_" + name, model_path, log);
  rt::MultibodyModel* model = reinterpret_cast<rt::MultibodyModel* (*)()>(l.factory)();
  void* handle = l.handle;
  auto shared = std::shared_ptr<rt::MultibodyModel>(model, [handle](rt::MultibodyModel* m) {
    delete m;
    dlclose(handle);
  });
  shared->set_parameters(eq.parameter_values);
  return shared;
}

}  // namespace eomc
