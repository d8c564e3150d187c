// Hostile but realistic command lines: every one ends with a clear message
// naming the option and exit status 2 (or 1 for a trim that did not converge), never a hang, an
// internal error or a file left behind.
#include "io/atomic_file.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace rotorad;
namespace fs = std::filesystem;

namespace {

void expect_input_error(const std::string& args, const std::string& named) {
  const auto r = test::run_cli(args);
  INFO(args << "\n" << r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find(named) != std::string::npos);
  CHECK(r.output.find("internal error") == std::string::npos);
  CHECK(r.output.size() < 600);  // short: no 300-digit ranges
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rotorad-cli-reliability-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("simulation options that would run forever or cannot be met", "[cli][simulate][reliability]") {
  expect_input_error("simulate uh60a --speed 60 --tf inf", "--tf");
  expect_input_error("simulate uh60a --speed 60 --tf nan", "--tf");
  expect_input_error("simulate uh60a --speed 60 --tf 1e9", "--tf");
  expect_input_error("simulate uh60a --speed 60 --points 100000000", "--points");
  expect_input_error("simulate uh60a --speed 60 --tolint inf", "--tolint");
  expect_input_error("simulate uh60a --speed 60 --tolint 1e-300", "--tolint");
  expect_input_error("simulate uh60a --speed 60 --input collective:step:1e5in@0.1", "travel");
  expect_input_error("simulate uh60a --speed 60 --input collective:step:1e308in@0.1", "travel");
  expect_input_error("simulate uh60a --speed 60 --input pitch_1s:step:120deg@0.1", "90 deg");
  expect_input_error("simulate uh60a --speed 60 --input collective:wobble:1@0.1", "unknown kind");
  const std::string csv = test::write_temp_file("huge-input.csv", "t,value\n0,0\n1,1e308\n");
  expect_input_error("simulate uh60a --speed 60 --input lateral:csv:" + csv, "travel");
}

TEST_CASE("numbers that are not numbers name their option", "[cli][reliability]") {
  expect_input_error("check-derivatives bousman --at trim --speed nan", "--speed");
  expect_input_error("trim uh60a --speed 50 --tolerance nan", "--tolerance");
  expect_input_error("trim uh60a --speed 50 --tolerance 0", "--tolerance");
  expect_input_error("linearize uh60a --speed 50 --azimuth nan", "--azimuth");
  expect_input_error("trim uh60a --speed ''", "--speed");
  expect_input_error("trim uh60a --speed inf", "--speed");
  expect_input_error("trim uh60a --speed 50 --climb nan", "--climb");
}

TEST_CASE("outputs that cannot be written: exit 2, nothing left behind", "[cli][reliability][files]") {
  const fs::path dir = fresh_dir("out");
  const fs::path occupied = dir / "occupied.json";
  fs::create_directories(occupied);
  const fs::path occupied_csv = dir / "occupied.csv";
  fs::create_directories(occupied_csv);
  expect_input_error("trim uh60a --speed 50 --out " + occupied.string(), "--out");
  expect_input_error("linearize uh60a --speed 50 --reduce body8 --out " + occupied.string(), "--out");
  expect_input_error("periodic uh60a --speed 50 --harmonics 1 --out " + occupied.string(), "--out");
  expect_input_error("simulate uh60a --speed 50 --tf 0.05 --out " + occupied_csv.string(), "--out");
  expect_input_error("downwash uh60a --out " + occupied.string(), "--out");
  expect_input_error("downwash uh60a --out /proc/rotorad/tables.json", "--out");
  for (const auto& e : fs::directory_iterator(dir)) {
    INFO(e.path());
    CHECK(e.path().string().find(".tmp") == std::string::npos);
  }
  // a directory that does not exist is not created behind the user's back
  expect_input_error("trim uh60a --speed 50 --out " + (dir / "no" / "such" / "x.json").string(), "does not exist");
  CHECK_FALSE(fs::exists(dir / "no"));
}

TEST_CASE("check-derivatives at a trim that did not converge says so", "[cli][check][reliability]") {
  const auto r = test::run_cli(
      "check-derivatives uh60a --at trim --speed 400 --set tail.rotor.max_iterations=1 "
      "--set tail.rotor.tolerance=1e-14");
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("did not converge") != std::string::npos);
}

TEST_CASE("a sweep into a directory that does not exist is refused, not created", "[cli][sweep][reliability]") {
  const fs::path dir = fresh_dir("sweep-out");
  expect_input_error("sweep uh60a --speed 0:50:100 --out " + (dir / "no" / "x.csv").string(), "does not exist");
  CHECK_FALSE(fs::exists(dir / "no"));
}

TEST_CASE("--out follows links and writes into FIFOs and devices instead of replacing them", "[cli][io][reliability]") {
  const fs::path d = fresh_dir("out-targets");
  // a symbolic link: the file behind it gets the result, the link stays a link
  const fs::path target = d / "target.json", link = d / "link.json";
  { std::ofstream(target) << "old\n"; }
  fs::create_symlink(target.filename(), link);  // relative, as users make them
  write_file_atomically(link.string(), "new\n");
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  std::string text;
  std::getline(std::ifstream(target), text);
  CHECK(text == "new");
  // a link to a file that does not exist yet: the file is made where the link points
  const fs::path dangling = d / "dangling.json", missing = d / "missing.json";
  fs::create_symlink(missing.filename(), dangling);
  write_file_atomically(dangling.string(), "made\n");
  CHECK(fs::is_symlink(fs::symlink_status(dangling)));
  CHECK(fs::is_regular_file(missing));
  // a FIFO is written into (a reader opened without blocking takes the bytes), not replaced
  const fs::path fifo = d / "pipe";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  write_file_atomically(fifo.string(), "through the pipe\n");
  char buffer[64] = {};
  const ssize_t n = read(reader, buffer, sizeof buffer - 1);
  close(reader);
  CHECK(std::string(buffer, n > 0 ? static_cast<size_t>(n) : 0) == "through the pipe\n");
  CHECK(fs::is_fifo(fs::symlink_status(fifo)));
  // devices are written through too (asked, not written: as root a rename would replace /dev/null)
  CHECK(output_target("/dev/null").write_through);
  CHECK(!output_target(target.string()).write_through);
  // the same from the command line, and no temporary file beside the link
  const auto r = test::run_cli("trim bousman --speed 0 --out " + link.string());
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  std::getline(std::ifstream(target), text);
  CHECK(text == "{");
  for (const auto& e : fs::directory_iterator(d)) CHECK(e.path().string().find(".tmp") == std::string::npos);
}

TEST_CASE("one rule for result file names and directories", "[cli][io][reliability]") {
  const fs::path d = fresh_dir("out-rules");
  // a name that is only an extension is refused by periodic as by linearize, before any work
  for (const char* command : {"linearize", "periodic"}) {
    const auto r = test::run_cli(std::string(command) + " bousman --speed 0 --out " + (d / ".mat").string());
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("must end in") != std::string::npos);
    CHECK(!fs::exists(d / ".mat"));
  }
  // downwash --out into a missing directory is refused, not created (its cache is created)
  const auto r = test::run_cli("downwash uh60a --out " + (d / "no" / "such" / "tables.json").string());
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("does not exist") != std::string::npos);
  CHECK(!fs::exists(d / "no"));
}

TEST_CASE("loadable input that ended as an internal error is a result or names its key or file", "[cli][reliability]") {
  // a state the model cannot evaluate: the state file is named (was "equation flap_1_eq is not
  // finite", exit 1, naming neither)
  const std::string state = test::write_temp_file("huge-rate.json", R"({"values": {"theta_x_dot": 1e300}})");
  expect_input_error("eval uh60a --state " + state, state);
  // a tail-rotor tolerance no double can meet: refused at load (eval at rest failed while a trim
  // passed)
  expect_input_error("eval uh60a --at-rest --set tail.rotor.tolerance=1e-20", "tail.rotor.tolerance");
  // a huge azimuth is an azimuth: a result
  const auto r = test::run_cli("linearize bousman --speed 0 --azimuth 1e308");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("internal error") == std::string::npos);
}

TEST_CASE("rough edges: hexadecimal numbers, a hold with no effect", "[cli][reliability]") {
  // "0x10" was read as 16 kt: numbers are decimal
  expect_input_error("trim uh60a --speed 0x10", "--speed");
  // a held torque without the rotor-speed equation changed nothing and was accepted
  expect_input_error("trim uh60a --speed 60 --hold torque=1", "torque");
}

TEST_CASE("work multipliers are bounded before the work starts", "[cli][reliability]") {
  // each of these was accepted and ran past any sensible time or memory
  expect_input_error("periodic uh60a --speed 100 --points 100000", "--points");
  expect_input_error("periodic uh60a --speed 100 --floquet --floquet-steps 1000000000", "--floquet-steps");
  expect_input_error("periodic uh60a --speed 100 --harmonics 1000", "--harmonics");
  expect_input_error("trim uh60a --speed 100 --set trim.azimuth_points=100000000", "trim.azimuth_points");
  expect_input_error("linearize uh60a --speed 100 --set linearization.azimuth_points=1000000",
                     "linearization.azimuth_points");
}
