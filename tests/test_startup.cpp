// Start-up: `rotorad --help` and `rotorad info` load neither MPI nor Ipopt (with MUMPS) nor ColPack
// nor libmatio nor HDF5 (they live in plugins opened on first use, core/plugin_loader.h), `info`
// reads no downwash cache, and the plugins still do their work when asked: an Ipopt trim runs
// through librotorad_ipopt.so (its Jacobian coloured through librotorad_colpack.so), a .mat file is written through
// librotorad_matio.so, a sweep under mpirun runs through librotorad_mpi.so, and a plugin that cannot be found is an
// error that names it (and the output file). What is loaded is read from the dynamic loader's own report
// (LD_DEBUG=files), which lists every object it maps, dlopen'ed ones included.
#include "io/matrix_export.h"
#include "core/plugin_loader.h"
#include "support.h"

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <string>
#include <sys/wait.h>

using namespace rotorad;
using Catch::Matchers::Contains;

namespace {

test::CommandResult run_shell(const std::string& cmd) {
  test::CommandResult r;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `rotorad ARGS` with the loader reporting every object it opens (to stderr, with the output).
test::CommandResult run_traced(const std::string& env, const std::string& args) {
  return run_shell("env LD_DEBUG=files " + env + " " + std::string(ROTORAD_CLI) + " " + args);
}

// Whether the loader's report says it mapped an object whose file name starts with `stem`
// (lines such as "  123:\tfile=libmpi.so.40 [0];  needed by ..." or
// "  123:\tfile=/path/librotorad_matio.so [0];  dynamically loaded by ...").
bool loaded(const std::string& report, const std::string& stem) {
  std::istringstream in(report);
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find("\tfile=");
    if (at == std::string::npos) continue;
    const size_t begin = at + 6, end = line.find(' ', begin);
    const std::string file = line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    const std::string base = file.substr(file.rfind('/') == std::string::npos ? 0 : file.rfind('/') + 1);
    if (base.rfind(stem, 0) == 0) return true;
  }
  return false;
}

std::string fresh_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(test::write_temp_file(name + ".keep", "")).parent_path() / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace

TEST_CASE("rotorad --help loads no MPI, Ipopt, ColPack, libmatio or HDF5", "[startup]") {
  const auto r = run_traced("", "--help");
  INFO(r.output.substr(0, 4000));
  REQUIRE(r.exit_code == 0);
  // the report is there (so that the checks below can fail): libc is always opened
  REQUIRE(loaded(r.output, "libc.so"));
  REQUIRE(r.output.find("Subcommands") != std::string::npos);
  // (not libgomp: ColPack's OpenMP runtime went with it, but UMFPACK links it too, and a build
  // without --as-needed, the sanitizers', keeps UMFPACK)
  for (const char* lib : {"libmpi", "libopen-pal", "libipopt", "libdmumps", "libmatio", "libhdf5", "libcurl",
                          "libgnutls", "libldap", "libColPack", "libsundials", "librotorad_"})
    CHECK_FALSE(loaded(r.output, lib));
}

TEST_CASE("rotorad info loads no MPI, Ipopt, libmatio or HDF5 and touches no downwash cache", "[startup]") {
  const std::string cache = fresh_dir("startup-cache");
  const auto r = run_traced("XDG_CACHE_HOME=" + cache, "info uh60a");
  INFO(r.output.substr(0, 4000));
  REQUIRE(r.exit_code == 0);
  REQUIRE(loaded(r.output, "libc.so"));
  CHECK(r.output.find("case uh60a") != std::string::npos);
  for (const char* lib : {"libmpi", "libipopt", "libdmumps", "libmatio", "libhdf5", "librotorad_"})
    CHECK_FALSE(loaded(r.output, lib));
  // `trim` builds and caches the tables in that directory; `info` neither reads nor writes them
  CHECK(std::filesystem::is_empty(cache));
}

TEST_CASE("an Ipopt trim runs through the Ipopt plugin, loaded only then", "[startup]") {
  const auto ipopt = run_traced("", "trim uh60a --speed 100 --solver ipopt");
  INFO(ipopt.output.substr(0, 4000));
  REQUIRE(ipopt.exit_code == 0);
  CHECK(ipopt.output.find("CONVERGED") != std::string::npos);
  CHECK(loaded(ipopt.output, "librotorad_ipopt.so"));
  CHECK(loaded(ipopt.output, "libipopt"));
  // its sparse Jacobian's columns are coloured through the ColPack plugin
  CHECK(loaded(ipopt.output, "librotorad_colpack.so"));
  CHECK(loaded(ipopt.output, "libColPack"));
  CHECK_FALSE(loaded(ipopt.output, "libmatio"));
  // the default solver (Powell hybrid) needs none of it
  const auto hybrid = run_traced("", "trim uh60a --speed 100");
  INFO(hybrid.output.substr(0, 4000));
  REQUIRE(hybrid.exit_code == 0);
  REQUIRE(loaded(hybrid.output, "libc.so"));
  CHECK_FALSE(loaded(hybrid.output, "librotorad_ipopt.so"));
  CHECK_FALSE(loaded(hybrid.output, "libipopt"));
  CHECK_FALSE(loaded(hybrid.output, "libColPack"));
}

TEST_CASE("the BDF integrators run through the SUNDIALS plugin, loaded only then", "[startup]") {
  for (const char* integrator : {"cvode", "ida"}) {
    INFO(integrator);
    const auto bdf = run_traced("", std::string("simulate uh60a --speed 100 --tf 0.2 --integrator ") + integrator);
    INFO(bdf.output.substr(0, 4000));
    REQUIRE(bdf.exit_code == 0);
    CHECK(loaded(bdf.output, "librotorad_sundials.so"));
    CHECK(loaded(bdf.output, integrator == std::string("cvode") ? "libsundials_cvode" : "libsundials_ida"));
  }
  // the explicit integrators need none of it
  const auto dopri = run_traced("", "simulate uh60a --speed 100 --tf 0.2 --integrator dopri54");
  INFO(dopri.output.substr(0, 4000));
  REQUIRE(dopri.exit_code == 0);
  REQUIRE(loaded(dopri.output, "libc.so"));
  CHECK_FALSE(loaded(dopri.output, "librotorad_sundials.so"));
  CHECK_FALSE(loaded(dopri.output, "libsundials"));
  // without the plugin: an error naming it and where it was looked for, not a crash
  const std::string empty = fresh_dir("startup-no-sundials");
  const auto r = run_shell("env ROTORAD_PLUGIN_DIR=" + empty + " " + std::string(ROTORAD_CLI) +
                           " simulate uh60a --speed 100 --tf 0.2 --integrator cvode");
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Contains("rotorad: error:") && Contains("librotorad_sundials.so") && Contains("SUNDIALS") &&
                           Contains(empty));
  CHECK_FALSE(r.output.find("internal error") != std::string::npos);
}

TEST_CASE("an Ipopt trim without its plugin is an error naming the plugin and where it was looked for", "[startup]") {
  const std::string empty = fresh_dir("startup-no-ipopt");
  const auto r = run_shell("env ROTORAD_PLUGIN_DIR=" + empty + " " + std::string(ROTORAD_CLI) +
                           " trim uh60a --speed 100 --solver ipopt");
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output,
             Contains("rotorad: error:") && Contains("librotorad_ipopt.so") && Contains("Ipopt") && Contains(empty));
  CHECK_FALSE(r.output.find("internal error") != std::string::npos);
}

TEST_CASE("an Ipopt trim without the colouring plugin is an error naming that plugin", "[startup]") {
  // the Ipopt plugin there, the ColPack one not: the sparse Jacobian's colouring cannot run
  namespace fs = std::filesystem;
  const std::string dir = fresh_dir("startup-no-colpack");
  const fs::path ipopt = fs::path(ROTORAD_CLI).parent_path() / "librotorad_ipopt.so";
  REQUIRE(fs::exists(ipopt));
  fs::create_symlink(ipopt, fs::path(dir) / "librotorad_ipopt.so");
  const auto r = run_shell("env ROTORAD_PLUGIN_DIR=" + dir + " " + std::string(ROTORAD_CLI) +
                           " trim uh60a --speed 100 --solver ipopt");
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output,
             Contains("rotorad: error:") && Contains("librotorad_colpack.so") && Contains("ColPack") && Contains(dir));
  CHECK_FALSE(r.output.find("internal error") != std::string::npos);
}

TEST_CASE("an Ipopt trim reads no ipopt.opt from the working directory", "[startup][reliability]") {
  // Ipopt's Initialize() would read one: max_iter 0 made the trim NOT CONVERGED and print_level 5
  // wrote Ipopt's log into the --json output
  const std::string dir = fresh_dir("startup-ipopt-opt");
  {
    std::ofstream f(dir + "/ipopt.opt");
    f << "max_iter 0\nprint_level 5\n";
  }
  const auto r =
      run_shell("cd " + dir + " && " + std::string(ROTORAD_CLI) + " trim uh60a --speed 100 --solver ipopt --json");
  INFO(r.output.substr(0, 4000));
  CHECK(r.exit_code == 0);
  CHECK(r.output.rfind("{", 0) == 0);  // nothing before the JSON
  CHECK(r.output.find("\"converged\": true") != std::string::npos);
  CHECK(r.output.find("This is Ipopt") == std::string::npos);
}

TEST_CASE("a .mat file is written through the matio plugin, loaded only then", "[startup][matrix_export]") {
  const std::string dir = fresh_dir("startup-mat");
  const std::string mat = dir + "/body8.mat";
  const auto r = run_traced("", "linearize uh60a --speed 100 --reduce body8 --out " + mat);
  INFO(r.output.substr(0, 4000));
  REQUIRE(r.exit_code == 0);
  CHECK(loaded(r.output, "librotorad_matio.so"));
  CHECK(loaded(r.output, "libmatio"));
  CHECK_FALSE(loaded(r.output, "libmpi"));
  const ExportSet e = read_mat(mat);
  REQUIRE(!e.matrices.empty());
  CHECK(e.matrices[0].first == "A");
  CHECK(e.matrices[0].second.rows() == 8);
}

TEST_CASE("a plugin that cannot be found is an error naming it and the output file", "[startup]") {
  const std::string empty = fresh_dir("startup-no-plugins");
  const std::string mat = fresh_dir("startup-mat-missing") + "/model.mat";
  const auto r = run_shell("env ROTORAD_PLUGIN_DIR=" + empty + " " + std::string(ROTORAD_CLI) +
                           " linearize uh60a --speed 100 --reduce body8 --out " + mat);
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains(mat) && Contains("librotorad_matio.so") && Contains(empty));
  CHECK_FALSE(std::filesystem::exists(mat));
  CHECK(std::filesystem::is_empty(std::filesystem::path(mat).parent_path()));
}

TEST_CASE("the plugin search: ROTORAD_PLUGIN_DIR alone, else beside the program, the loader and the build tree",
          "[startup]") {
  setenv("ROTORAD_PLUGIN_DIR", "/somewhere", 1);
  CHECK(plugin_candidates("librotorad_matio.so") == std::vector<std::string>{"/somewhere/librotorad_matio.so"});
  unsetenv("ROTORAD_PLUGIN_DIR");
  const auto c = plugin_candidates("librotorad_matio.so");
  REQUIRE(c.size() >= 3);
  const std::string exe_dir = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  // this test program is the object holding the loader: first the installed layout beside it
  // (bin/ -> lib/rotorad/), then its own directory
  CHECK(c[0].find("rotorad/librotorad_matio.so") != std::string::npos);
  CHECK(c[1] == exe_dir + "/librotorad_matio.so");
  CHECK(std::find(c.begin(), c.end(), "librotorad_matio.so") != c.end());
  // and it finds the build tree's plugin
  CHECK_NOTHROW(open_plugin("librotorad_matio.so", "a test", 2 /* RTLD_NOW */));
}

TEST_CASE("a sweep under mpirun opens the MPI plugin; without it, an error naming the plugin", "[startup][mpi]") {
  if (run_shell("command -v mpirun").exit_code != 0) {
    WARN("mpirun is not on PATH: the MPI plugin is not tested");
    return;
  }
  const std::string mpirun =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader mpirun --oversubscribe -np 2 ";
  const std::string dir = fresh_dir("startup-mpi");
  const auto ok = run_shell("env " + mpirun + "env LD_DEBUG=files " + std::string(ROTORAD_CLI) +
                            " sweep uh60a --speed 60:20:100 --out " + dir + "/ok.csv");
  INFO(ok.output.substr(0, 4000));
  if (ok.output.find("built without MPI") != std::string::npos) {
    WARN("rotorad was built without MPI: the MPI plugin is not tested");
    return;
  }
  REQUIRE(ok.exit_code == 0);
  CHECK(loaded(ok.output, "librotorad_mpi.so"));
  CHECK(loaded(ok.output, "libmpi"));
  CHECK(ok.output.find("(2 ranks)") != std::string::npos);

  const std::string empty = fresh_dir("startup-no-plugins-mpi");
  const auto bad = run_shell("env " + mpirun + "env ROTORAD_PLUGIN_DIR=" + empty + " " + std::string(ROTORAD_CLI) +
                             " sweep uh60a --speed 60:20:100 --out " + dir + "/bad.csv");
  INFO(bad.output);
  CHECK(bad.exit_code != 0);
  CHECK_THAT(bad.output, Contains("command line: mpirun") && Contains("librotorad_mpi.so") && Contains(empty));
  CHECK_FALSE(std::filesystem::exists(dir + "/bad.csv"));
}
