// Output safety: a signal leaves no partial output, concurrent compiles into one cache both
// succeed, a corrupt cached library is rebuilt, no NaN reaches a CSV file.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "analysis/compile_model.hpp"
#include "derive/pipeline.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;
namespace fs = std::filesystem;

// Runs write_files_atomically in a child that receives `sig` after the second temporary is
// written; returns the child's wait status.
int interrupted_write(const std::vector<std::pair<fs::path, std::string>>& files, int sig) {
  pid_t pid = fork();
  if (pid == 0) {
    static int signal_number;
    signal_number = sig;
    eomc::detail::after_temporary_written = [](size_t i) {
      if (i == 1) raise(signal_number);
    };
    try {
      eomc::write_files_atomically(files);
    } catch (...) {
    }
    _exit(0);  // not reached: the signal ends the child
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(OutputSafety, ASignalWhileWritingASetLeavesNoFileNoTemporaryAndNoNewDirectory) {
  for (int sig : {SIGINT, SIGTERM}) {
    auto dir = scratch_dir("signal-" + std::to_string(sig));
    fs::path out = dir / "new" / "deeper";
    int status = interrupted_write({{out / "a.csv", "a"}, {out / "b.csv", "b"}, {out / "c.json", "c"}}, sig);
    ASSERT_TRUE(WIFSIGNALED(status)) << status;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_FALSE(fs::exists(dir / "new")) << "the directories it created are gone";
    EXPECT_TRUE(fs::is_empty(dir));
    // Into an existing directory: it stays, with nothing in it.
    int status2 = interrupted_write({{dir / "a.csv", "a"}, {dir / "b.csv", "b"}}, sig);
    ASSERT_TRUE(WIFSIGNALED(status2));
    EXPECT_TRUE(fs::exists(dir));
    EXPECT_TRUE(fs::is_empty(dir));
  }
}

TEST(OutputSafety, WithoutASignalTheWholeSetIsWritten) {
  auto dir = scratch_dir("signal-none");
  eomc::write_files_atomically({{dir / "x" / "a.csv", "a"}, {dir / "x" / "b.csv", "bb"}});
  EXPECT_EQ(read_file((dir / "x" / "a.csv").string()), "a");
  EXPECT_EQ(read_file((dir / "x" / "b.csv").string()), "bb");
  EXPECT_FALSE(fs::exists(dir / "x" / "a.csv.eomc-tmp"));
}

TEST(OutputSafety, AnInterruptedSimulationWritesNothing) {
  // The real command in a child process, stopped by SIGTERM once its first file is written to a
  // temporary.
  auto dir = scratch_dir("signal-simulate");
  std::string scenario = write_file(dir / "s.toml", "[scenario]\nduration = 0.05\nstep = 0.001\n\n[[cases]]\nname = \"a\"\n\n[[cases]]\nname = \"b\"\n");
  pid_t pid = fork();
  if (pid == 0) {
    eomc::detail::after_temporary_written = [](size_t) { raise(SIGTERM); };
    run({"simulate", data_path("models/quarter_car.toml"), scenario, "-o", (dir / "out").string()});
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(OutputSafety, NoNaNReachesACsvFile) {
  // log(t) is -inf at t = 0, where the tyre force kt (zr - zu) is sampled; the exact method's
  // nodes inside each step keep the state finite, so only the output column is not.
  auto dir = scratch_dir("nan");
  std::string scenario = write_file(dir / "s.toml", "[scenario]\nduration = 0.01\nstep = 0.001\nmethod = \"exponential\"\n"
                                                    "outputs = [\"zs\", \"tyre\"]\n\n[inputs]\nzr = \"log(t)\"\n");
  CliResult r = run({"simulate", data_path("models/quarter_car.toml"), scenario, "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(r.err, scenario + ": error: case 'nominal': column 'tyre' is NaN at t = 0 (an input or the solution is not finite there); "
                              "nothing written\n");
}

TEST(OutputSafety, TwoConcurrentCompilesIntoOneCacheBothSucceedAndACorruptLibraryIsRebuilt) {
  auto dir = scratch_dir("compile-race");
  setenv("EOMC_CACHE_DIR", (dir / "cache").c_str(), 1);
  eomc::Derivation d = eomc::derive_model_file(data_path("models/quarter_car.toml"));
  std::string bytes = read_file(data_path("models/quarter_car.toml"));
  // Two processes build the same model into the empty cache at once (processes: a library
  // stays loaded in the process that opened it, so the rebuild below must not have opened it).
  pid_t children[2];
  for (auto& child : children) {
    child = fork();
    if (child == 0) {
      std::ostringstream log;
      try {
        auto m = eomc::compile_and_load(d, data_path("models/quarter_car.toml"), bytes, log);
        _exit(m ? 0 : 1);
      } catch (...) {
        _exit(2);
      }
    }
  }
  for (pid_t child : children) {
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  // One library, no build directory left behind.
  std::vector<fs::path> libs;
  for (const auto& e : fs::recursive_directory_iterator(dir / "cache")) {
    if (e.path().filename() == "libquarter_car.so") libs.push_back(e.path());
    EXPECT_EQ(e.path().filename().string().rfind("build-", 0), std::string::npos) << e.path();
  }
  ASSERT_EQ(libs.size(), 1u);
  // Corrupt it: detected by dlopen, rebuilt, loaded.
  write_file(libs[0].string() + ".bad", "not a shared library");
  fs::rename(libs[0].string() + ".bad", libs[0]);
  std::ostringstream log;
  auto m = eomc::compile_and_load(d, data_path("models/quarter_car.toml"), bytes, log);
  ASSERT_TRUE(m);
  EXPECT_NE(log.str().find("eomc: the cached solver " + libs[0].string() + " is unusable ("), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("); rebuilding it\n"), std::string::npos) << log.str();
  EXPECT_GT(fs::file_size(libs[0]), 1000u);
  EXPECT_EQ(m->n_coordinates(), 2u);
  unsetenv("EOMC_CACHE_DIR");
}

}  // namespace
