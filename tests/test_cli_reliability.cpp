// Hostile but realistic command lines: every one ends with a clear message
// naming the option and exit status 2 (or 1 for a trim that did not converge), never a hang, an
// internal error or a file left behind.
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <filesystem>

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
