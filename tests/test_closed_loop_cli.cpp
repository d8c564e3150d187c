// The blocks and the rotor-speed DOF through the command line: [[blocks]] in a case file and
// their errors (file, key, reason, exit 2), a closed-loop simulation beside its closed-loop
// linear model, `linearize --closed-loop`, and the rotor speed answering a torque step with the
// rotor's polar inertia.
#include "ad/jacobian.h"
#include "core/layout.h"
#include "io/case_file.h"
#include "io/model_from_case.h"
#include "sim/integrator.h"
#include "tests/support.h"
#include "trim/harmonic_balance.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace rotorad;

namespace {

// The UH-60A with a pitch-rate gyro and a pitch damper on the longitudinal cyclic.
const char* kPitchDamper = R"(
[[blocks]]
role = "S"
name = "pitch-rate gyro"
inputs = ["q"]
A = [[-50.0]]
B = [[50.0]]
C = [[1.0]]

[[blocks]]
role = "C"
name = "pitch damper"
outputs = ["pitch_1s"]
D = [[-0.2]]
)";

std::string case_with(const std::string& name, const std::string& blocks) {
  return test::write_temp_file(name, test::read_source_file("cases/uh60a.toml") + blocks);
}

}  // namespace

TEST_CASE("[[blocks]] in a case file: parsed sizes and every error names the file and key", "[cli][blocks]") {
  const std::string base = test::read_source_file("cases/uh60a.toml");
  {
    const Case c = parse_case(base + kPitchDamper, "damper.toml");
    REQUIRE(c.blocks.size() == 2);
    CHECK(c.blocks[0].role == "S");
    CHECK(c.blocks[0].A.rows() == 1);
    CHECK(c.blocks[0].D.rows() == 1);
    CHECK(c.blocks[0].D.cols() == 1);
    CHECK(c.blocks[0].D(0, 0) == 0.0);  // omitted: zero
    CHECK(c.blocks[1].A.rows() == 0);
    CHECK(c.blocks[1].B.cols() == 1);
    CHECK(c.blocks[1].outputs == std::vector<std::string>{"pitch_1s"});
  }
  auto fails = [&](const std::string& blocks, const std::string& key, const std::string& reason) {
    INFO(blocks);
    try {
      parse_case(base + blocks, "bad.toml");
      FAIL("no error");
    } catch (const CaseError& e) {
      CHECK(e.file() == "bad.toml");
      CHECK(e.key() == key);
      CHECK_THAT(e.reason(), Catch::Contains(reason));
    }
  };
  fails("[[blocks]]\nD = [[1.0]]\n", "blocks[0].role", "missing required key");
  fails("[[blocks]]\nrole = \"X\"\nD = [[1.0]]\n", "blocks[0].role", "unknown role");
  fails("[[blocks]]\nrole = \"C\"\nD = [[1.0]]\ngain = 2\n", "blocks[0].gain", "unknown key");
  fails("[[blocks]]\nrole = \"C\"\nD = [[1.0]]\n[[blocks]]\nrole = \"C\"\nD = [[2.0]]\n", "blocks[1].role",
        "a second C block");
  fails("[[blocks]]\nrole = \"A\"\nA = [[1.0, 2.0]]\nB = [[1.0]]\nC = [[1.0, 0.0]]\n", "blocks[0].A", "square");
  fails("[[blocks]]\nrole = \"A\"\nA = [[1.0]]\nB = [[1.0], [2.0]]\nC = [[1.0]]\n", "blocks[0].B", "has 2 rows");
  fails("[[blocks]]\nrole = \"S\"\ninputs = [\"q\"]\nA = [[-1.0]]\nB = [[1.0]]\nC = [[1.0]]\nD = [[0.5]]\n",
        "blocks[0].D", "may not depend on its input");
  fails("[[blocks]]\nrole = \"S\"\nA = [[-1.0]]\nB = [[1.0]]\nC = [[1.0]]\n", "blocks[0]", "names the signals");
  fails("[[blocks]]\nrole = \"C\"\ninputs = [\"a\", \"b\"]\nD = [[1.0]]\n", "blocks[0].inputs", "names 2 inputs");
  fails("[[blocks]]\nrole = \"C\"\nD = [[1.0, \"x\"]]\n", "blocks[0].D[0][1]", "expected a float");
  fails("[[blocks]]\nrole = \"C\"\noutputs = [\"pitch_1s\"]\n", "blocks[0]", "number of inputs");
  // wiring errors appear where the blocks meet the model's signals
  const std::string bad = case_with(
      "bad_signal.toml", std::string(kPitchDamper).replace(std::string(kPitchDamper).find("[\"q\"]"), 5, "[\"qq\"]"));
  const auto r = test::run_cli("simulate " + bad + " --tf 0.1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains(bad) && Catch::Contains("blocks") && Catch::Contains("unknown signal \"qq\""));
}

TEST_CASE("closed-loop simulation and linearization through the command line", "[cli][blocks][physics]") {
  const std::string file = case_with("damper.toml", kPitchDamper);
  const std::string closed = test::write_temp_file("closed.csv", ""), open = test::write_temp_file("open.csv", "");
  const std::string args =
      " --speed 100 --tf 4 --points 41 --tolint 1e-5 --linear --input longitudinal:step:0.2in@0.5 --out ";
  auto r = test::run_cli("simulate " + file + args + closed);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  REQUIRE(test::run_cli("simulate " + file + " --open-loop" + args + open).exit_code == 0);
  const auto rc = test::read_csv(closed), ro = test::read_csv(open);
  REQUIRE(rc.size() == 41);
  REQUIRE(rc[0].count("S_x1") == 1);
  REQUIRE(rc[0].count("command_pitch_1s_deg") == 1);
  REQUIRE(ro[0].count("S_x1") == 0);
  // the damper feeds back q: G's pitch_1s differs from the command; nonlinear follows the
  // closed-loop linear model, and the open loop is far away
  double peak = 0.0, gap = 0.0, open_gap = 0.0, feedback = 0.0;
  for (size_t k = 0; k < rc.size(); ++k) {
    const double q = rc[k].at("q") - rc[0].at("q"), ql = rc[k].at("linear_q") - rc[0].at("linear_q");
    peak = std::max(peak, std::abs(ql));
    gap = std::max(gap, std::abs(q - ql));
    open_gap = std::max(open_gap, std::abs(ro[k].at("q") - rc[k].at("q")));
    feedback = std::max(feedback, std::abs(rc[k].at("d_pitch_1s_deg") - rc[k].at("command_pitch_1s_deg")));
    // the command is the pilot's step through the mixer, the same in both runs
    CHECK(rc[k].at("command_pitch_1s_deg") == Approx(ro[k].at("d_pitch_1s_deg")).margin(1e-12));
  }
  INFO("peak " << peak << " gap " << gap << " open-closed " << open_gap << " feedback (deg) " << feedback);
  CHECK(gap < 0.06 * peak);
  CHECK(open_gap > 0.5 * peak);
  // IDA on the closed loop's implicit form gives the same response
  const std::string closed_ida = test::write_temp_file("closed_ida.csv", "");
  REQUIRE(test::run_cli("simulate " + file + args + closed_ida + " --integrator ida").exit_code == 0);
  const auto ri = test::read_csv(closed_ida);
  REQUIRE(ri.size() == rc.size());
  for (size_t k = 0; k < rc.size(); ++k) CHECK(ri[k].at("q") == Approx(rc[k].at("q")).margin(0.03 * peak));
  // feedback = 0.2 * q_m in deg when q is rad/s
  CHECK(feedback > 0.2 * 0.5 * peak * 57.29);
  std::ifstream meta(closed.substr(0, closed.size() - 4) + ".json");
  nlohmann::json j;
  meta >> j;
  CHECK(j["blocks"].size() == 4);
  CHECK(j["blocks"][2]["name"] == "pitch-rate gyro");
  CHECK(j["linear_model"]["closed_loop"] == true);
  CHECK(j["linear_model"]["states"] == 29);
  CHECK(j["initial_conditions"]["residual_norm"].get<double>() < 1e-12);
  CHECK(j["warnings"].empty());
  // a destabilising gain: the run completes, and says plainly that it left the model's range
  const std::string wild = test::write_temp_file("wild.csv", "");
  r = test::run_cli(
      "simulate uh60a --speed 100 --tf 2 --set 'blocks=[{role=\"S\", inputs=[\"q\"], A=[[-50.0]], "
      "B=[[50.0]], C=[[1.0]]}, {role=\"C\", outputs=[\"pitch_1s\"], D=[[50.0]]}]' --out " +
      wild);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("warning: pitch_1s moved"));
  std::ifstream wm(wild.substr(0, wild.size() - 4) + ".json");
  nlohmann::json wj;
  wm >> wj;
  CHECK_FALSE(wj["warnings"].empty());

  // linearize --closed-loop: one more state (the gyro) and the controls as outputs
  const std::string lin = test::write_temp_file("closed_lin.json", "");
  r = test::run_cli("linearize " + file + " --speed 100 --closed-loop --out " + lin);
  REQUIRE(r.exit_code == 0);
  std::ifstream lf(lin);
  nlohmann::json l;
  lf >> l;
  CHECK(l["states"].size() == 29);
  CHECK(l["states"].back()["name"] == "S_x1");
  CHECK(l["outputs"].back()["name"] == "theta_0TR");
  CHECK(l["closed_loop"]["commands"].size() == 4);
  CHECK(test::run_cli("linearize uh60a --closed-loop").exit_code == 2);  // no blocks
  // the same blocks from a separate file on the built-in case give the same closed-loop model
  const std::string blocks_file = test::write_temp_file("damper_blocks.toml", kPitchDamper);
  const std::string lin2 = test::write_temp_file("closed_lin2.json", "");
  REQUIRE(
      test::run_cli("linearize uh60a --blocks " + blocks_file + " --speed 100 --closed-loop --out " + lin2).exit_code ==
      0);
  std::ifstream lf2(lin2);
  nlohmann::json l2;
  lf2 >> l2;
  CHECK(l2["A"] == l["A"]);
  // and so does the example shipped in cases/blocks (kept valid by this check)
  const std::string lin3 = test::write_temp_file("closed_lin3.json", "");
  REQUIRE(test::run_cli("linearize uh60a --blocks " + std::string(ROTORAD_SOURCE_DIR) +
                        "/cases/blocks/uh60a-pitch-damper.toml --speed 100 --closed-loop --out " + lin3)
              .exit_code == 0);
  std::ifstream lf3(lin3);
  nlohmann::json l3;
  lf3 >> l3;
  CHECK(l3["A"] == l["A"]);
  const std::string bad_blocks = test::write_temp_file("bad_blocks.toml",
                                                       "[[blocks]]\nrole = \"S\"\ninputs = [\"qq\"]\n"
                                                       "A = [[-1.0]]\nB = [[1.0]]\nC = [[1.0]]\n");
  r = test::run_cli("simulate uh60a --blocks " + bad_blocks + " --tf 0.1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains(bad_blocks + ": blocks:") && Catch::Contains("unknown signal \"qq\""));
  const std::string not_blocks = test::write_temp_file("not_blocks.toml", "[rotor]\nblades = 3\n");
  r = test::run_cli("simulate uh60a --blocks " + not_blocks + " --tf 0.1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains(not_blocks + ": rotor: unknown key"));
  CHECK(test::run_cli("linearize " + file + " --closed-loop --reduce body8").exit_code == 2);  // full model only
}

TEST_CASE("rotor-speed DOF: a torque step decelerates the rotor with its polar inertia", "[cli][sim][physics]") {
  // Hover, flap only, fuselage clamped: right after a torque step dQ the rotor speed changes at
  // dQ / J (J the polar inertia, -dE_psi / dpsi''), before the aerodynamic torque has changed
  // much. The difference of two runs (with and without the step) removes the trim's residual
  // vibration. Without a step the rotor speed holds its trim value.
  const std::string sel =
      " --set 'integration.rotor_dofs=[\"flap\"]' --set 'integration.fixed_dofs=[]' "
      "--set 'integration.fixed_rate_dofs=[]' --set 'integration.fixed_equations=[]' ";
  const std::string base = "simulate uh60a --speed 0 --rotor-speed-dof --tf 0.7 --points 15 --tolint 1e-7" + sel;
  const std::string a = test::write_temp_file("rpm_hold.csv", ""), b = test::write_temp_file("rpm_step.csv", "");
  auto r = test::run_cli(base + "--out " + a);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  REQUIRE(test::run_cli(base + "--input torque:step:-2000@0.5 --out " + b).exit_code == 0);
  const auto ra = test::read_csv(a), rb = test::read_csv(b);
  REQUIRE(ra.size() == 15);
  REQUIRE(ra[0].count("psi_dot") == 1);
  REQUIRE(ra[0].count("d_torque") == 1);
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const Layout& L = model.layout();
  // (the hover trim has cyclic pitch: a small 4/rev torque ripple remains)
  for (const auto& row : ra) CHECK(row.at("psi_dot") == Approx(c.helicopter.rotor.omega).epsilon(1e-4));
  // J at the hover trim
  trim::HarmonicBalance hb(model, c.trim, trim::FlightCondition{});
  const trim::TrimRun t = trim::run_trim(hb, {});
  REQUIRE(t.converged());
  Eigen::MatrixXd dE, dY;
  ad::jacobian(model, Representation{}, hb.state_at(t.result.V, 0.0), {L.fdd() + kPsi}, dE, dY);
  const double J = -dE(L.f_eq() + kPsi, 0);
  REQUIRE(J > 1000.0);  // slug ft^2
  for (size_t k = 0; k < rb.size(); ++k) {
    const double time = rb[k].at("t"), d = rb[k].at("psi_dot") - ra[k].at("psi_dot");
    if (time <= 0.5) {
      CHECK(d == Approx(0.0).margin(1e-9));
    } else if (time <= 0.6 + 1e-9) {
      INFO("t = " << time << ": d psi' = " << d << ", dQ t / J = " << -2000.0 * (time - 0.5) / J);
      CHECK(d == Approx(-2000.0 * (time - 0.5) / J).epsilon(0.03));
    }
  }
  CHECK(rb.back().at("psi_dot") < ra.back().at("psi_dot") - 0.01);

  // a proportional governor (S on psi', C driving the torque) holds the speed much closer
  const std::string gov = test::write_temp_file("rpm_governor.csv", ""),
                    free = test::write_temp_file("rpm_free.csv", "");
  const std::string run =
      "simulate uh60a --speed 100 --rotor-speed-dof --tf 4 --points 5 --input torque:step:-2000@0.5 ";
  const std::string blocks =
      "--set 'blocks=[{role=\"S\", inputs=[\"psi_dot\"], A=[[-20.0]], B=[[20.0]], C=[[1.0]]}, "
      "{role=\"C\", outputs=[\"torque\"], D=[[-20000.0]]}]' ";
  r = test::run_cli(run + blocks + "--out " + gov);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  REQUIRE(test::run_cli(run + "--out " + free).exit_code == 0);
  const double droop_gov = 27.0 - test::read_csv(gov).back().at("psi_dot"),
               droop_free = 27.0 - test::read_csv(free).back().at("psi_dot");
  INFO("droop with governor " << droop_gov << ", without " << droop_free);
  CHECK(droop_gov > 0.0);
  CHECK(droop_gov < droop_free / 3.0);
}
