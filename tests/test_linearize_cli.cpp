// rotorad linearize: the JSON of a full and of a reduced model (names, sizes, matrices,
// eigenvalues), the body8 model's structure (kinematics rows), AD against the seed's central
// differences through the CLI, no model about a trim that did not converge, and bad options.
#include "io/matrix_export.h"
#include "tests/support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace rotorad;

namespace {

nlohmann::json run_json(const std::string& args) {
  const auto r = test::run_cli(args + " --json");
  INFO(args << "\n" << r.output);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.output);
}

}  // namespace

TEST_CASE("rotorad linearize writes a named state-space model", "[cli][linear]") {
  const auto j = run_json("linearize uh60a --speed 100");
  for (const char* key : {"frame", "states", "inputs", "outputs", "A", "B", "C", "D", "eigenvalues"})
    CHECK(j.contains(key));
  CHECK(j["frame"] == "nonrotating");
  const size_t n = j["states"].size(), m = j["inputs"].size(), p = j["outputs"].size();
  CHECK(n == 28);  // flap and lag of 4 blades with rates, 3 angles, 6 rates, 3 inflow states
  CHECK(m == 4);
  CHECK(j["A"].size() == n);
  CHECK(j["A"][0].size() == n);
  CHECK(j["B"][0].size() == m);
  CHECK(j["C"].size() == p);
  CHECK(j["eigenvalues"].size() == n);
  for (const auto& e : j["eigenvalues"]) {
    CHECK(e["frequency"].get<double>() == Approx(std::hypot(e["re"].get<double>(), e["im"].get<double>())));
    CHECK(e.contains("label"));
  }
  CHECK(j["states"][0]["name"] == "flap_0");
  CHECK(j["states"][0]["unit"] == "rad");
}

TEST_CASE("the 8-state body model of the seed's GEN HEL comparison", "[cli][linear][physics]") {
  const auto j = run_json("linearize uh60a --speed 100 --reduce body8");
  REQUIRE(j["states"].size() == 8);
  const std::vector<std::string> names = {"u", "w", "q", "theta", "v", "p", "phi", "r"};
  for (size_t i = 0; i < 8; ++i) CHECK(j["states"][i]["name"] == names[i]);
  CHECK(j["inputs"][0]["name"] == "longitudinal");  // pilot inputs through the mixer
  CHECK(j["inputs"][0]["unit"] == "in");
  // kinematics: theta' = q cos(phi) - r sin(phi) ~ q at small roll (deg and deg/s both)
  const auto& A = j["A"];
  CHECK(A[3][2].get<double>() == Approx(1.0).margin(0.01));
  CHECK(std::abs(A[3][7].get<double>()) < 0.05);
  // no input enters the Euler-angle rows directly
  for (size_t k = 0; k < 4; ++k) CHECK(std::abs(j["B"][3][k].get<double>()) < 1e-9);
  // every eigenvalue of the 8-state model is slow compared with the rotor (|lambda| < 10 1/s)
  for (const auto& e : j["eigenvalues"]) CHECK(e["frequency"].get<double>() < 10.0);
}

TEST_CASE("linearize: AD and the seed's central differences agree", "[cli][linear]") {
  const auto ad = run_json("linearize uh60a --speed 60 --azimuth 10 --reduce quasi-static");
  const auto fd = run_json("linearize uh60a --speed 60 --azimuth 10 --reduce quasi-static --derivatives fd");
  const auto& a = ad["A"];
  double scale = 0.0, diff = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t k = 0; k < a[i].size(); ++k) {
      scale = std::max(scale, std::abs(a[i][k].get<double>()));
      diff = std::max(diff, std::abs(a[i][k].get<double>() - fd["A"][i][k].get<double>()));
    }
  CHECK(diff <= 1e-4 * scale);
  CHECK(ad["azimuth_deg"].get<double>() == 10.0);
}

TEST_CASE("linearize refuses a trim that did not converge and bad options", "[cli][linear]") {
  const auto r = test::run_cli("linearize uh60a --set environment.air_density=0.0");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("no linear model") != std::string::npos);
  const auto bad = test::run_cli("linearize uh60a --reduce nothing");
  CHECK(bad.exit_code == 2);
  const auto sel = test::run_cli("linearize uh60a --set 'linearization.fixed_rate_dofs=[\"theta_y\"]'");
  CHECK(sel.exit_code == 2);
  CHECK(sel.output.find("linearization") != std::string::npos);
  const auto ext = test::run_cli("linearize uh60a --out /tmp/model.txt");
  CHECK(ext.exit_code == 2);
}

TEST_CASE("linearize exports MATLAB/Octave .mat and CSV files", "[cli][linear][export]") {
  const std::string mat = test::write_temp_file("lin.mat", "");
  const auto r = test::run_cli("linearize uh60a --speed 100 --reduce body8 --out " + mat);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const ExportSet e = read_mat(mat);
  auto matrix = [&](const std::string& n) {
    for (const auto& [name, m] : e.matrices)
      if (name == n) return m;
    FAIL("no matrix " << n);
    return Eigen::MatrixXd();
  };
  auto list = [&](const std::string& n) {
    for (const auto& [name, l] : e.name_lists)
      if (name == n) return l;
    FAIL("no name list " << n);
    return std::vector<std::string>();
  };
  CHECK(matrix("A").rows() == 8);
  CHECK(matrix("B").cols() == 4);
  CHECK(list("states") == std::vector<std::string>{"u", "w", "q", "theta", "v", "p", "phi", "r"});
  CHECK(list("inputs")[2] == "collective");
  CHECK(matrix("eigenvalues").rows() == 8);
  // the same numbers as the JSON, to full precision
  const auto j = nlohmann::json::parse(test::run_cli("linearize uh60a --speed 100 --reduce body8 --json").output);
  CHECK(matrix("A")(2, 3) == j["A"][2][3].get<double>());
  const std::string csv = test::write_temp_file("lin.csv", "");
  CHECK(test::run_cli("linearize uh60a --speed 100 --reduce body8 --out " + csv).exit_code == 0);
  std::ifstream in(csv);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.rfind("block,row,column,row_name,column_name,value", 0) == 0);
  CHECK(text.find("A,1,1,u,u,") != std::string::npos);
}
