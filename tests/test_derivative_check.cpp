// The derivative checker: AD and central differences agree block by block on every built-in
// case at rest and at random states, and a model whose AD derivative is deliberately wrong
// is caught, with the offending entry named.
#include "ad/derivative_check.h"
#include "io/model_from_case.h"
#include "tests/support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace rotorad;

namespace {

// A flap spring whose derivative AD cannot see: value_of() cuts the derivative chain.
struct OpaqueFlapSpring {
  template <typename T>
  Vec3<T> operator()(const HingeState<T>& s) const {
    Vec3<T> q = Vec3<T>::Zero();
    q(0) = T(-50.0 * value_of(s.angle(0)));
    return q;
  }
};

}  // namespace

TEST_CASE("AD agrees with central differences block by block on every built-in case", "[ad][check]") {
  Representation nonrot;
  nonrot.rotor_nonrotating = nonrot.controls_nonrotating = nonrot.outputs_nonrotating = true;
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    const Model model = build_model(load_case(name));
    for (const Representation& rep : {Representation{}, nonrot}) {
      for (const Eigen::VectorXd& X : {rest_state(model), random_state(model, 3u, 0.08)}) {
        const ad::DerivativeCheck r = ad::check_derivatives(model, rep, X);
        for (const auto& b : r.blocks) {
          INFO(name << " block " << ad::block_name(b.block) << " worst " << b.worst_entry << " rel "
                    << b.max_rel_difference);
          CHECK(b.agrees());
        }
      }
    }
  }
}

TEST_CASE("a wrong derivative is reported", "[ad][check]") {
  Model model(test::simple_helicopter(3, HingeSequence::kFlpt));
  model.set_spring_model(std::make_shared<SpringModelAdapter<OpaqueFlapSpring>>(OpaqueFlapSpring{}, "opaque"));
  const ad::DerivativeCheck r = ad::check_derivatives(model, Representation{}, random_state(model, 2u, 0.1));
  CHECK_FALSE(r.agrees());
  bool found = false;
  for (const auto& b : r.blocks)
    if (b.block == ad::Block::kRotorDof) {
      CHECK(b.disagreements == 3);  // one flap equation per blade
      found = b.worst_entry.find("flap_") != std::string::npos;
    }
  CHECK(found);
}

TEST_CASE("check-derivatives on the command line", "[cli][check]") {
  const auto r = test::run_cli("check-derivatives bousman --at random --json");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.output);
  CHECK(j["agrees"] == true);
  CHECK(j["blocks"].size() == 10);
  CHECK(j["blocks"][0].contains("worst_entry"));
  CHECK(j["blocks"][0]["seconds_ad"].get<double>() > 0.0);
  for (const std::string cmd :
       {"check-derivatives bousman --at trim", "check-derivatives uh60a --at trim --speed 168.8"}) {
    const auto t = test::run_cli(cmd + " --json");
    INFO(t.output);
    CHECK(t.exit_code == 0);
    CHECK(nlohmann::json::parse(t.output)["agrees"] == true);
  }
  const auto bad = test::run_cli("check-derivatives bousman --at sideways");
  CHECK(bad.exit_code == 2);
}
