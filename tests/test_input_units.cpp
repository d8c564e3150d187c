// The one place that knows which model inputs are angles (core/input_units.h): by name and by
// X index they agree on every input of every built-in case in both representations, and the
// known quantities are what users give in degrees.
#include "core/input_units.h"
#include "io/model_from_case.h"

#include <catch2/catch.hpp>

using namespace rotorad;

TEST_CASE("input quantities by name agree with the layout's blocks", "[units]") {
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    const Case c = load_case(name);
    const Model model(c.helicopter);
    const Layout& L = model.layout();
    for (const bool nonrotating : {false, true}) {
      const auto names = layout_names(L, nonrotating, nonrotating, false).x;
      REQUIRE(static_cast<int>(names.size()) == L.size_x());
      for (int i = 0; i < L.size_x(); ++i) {
        INFO(name << " " << names[i] << (nonrotating ? " (nonrotating)" : " (rotating)"));
        CHECK(input_quantity(names[i]) == input_quantity(L, i));
      }
    }
  }
}

TEST_CASE("angles, rates and other inputs", "[units]") {
  for (const char* angle : {"pitch_0", "pitch_1s", "pitch_3", "theta_x", "theta_y", "theta_z", "theta_0TR", "i_TS1",
                            "i_TS5", "flap_1", "flap_1c", "lag_d", "torsion_2", "psi"})
    CHECK(is_angle_input(angle));
  for (const char* rate : {"theta_y_dot", "flap_1_dot", "psi_dot"})
    CHECK(input_quantity(rate) == InputQuantity::kAngularRate);
  for (const char* other : {"torque", "gust_x", "R_mx", "R_mx_dot", "lambda_0", "flap_moment_1", "lag_moment_2",
                            "flap_1_ddot", "theta_y_ddot", "collective", "nonsense"})
    CHECK(input_quantity(other) == InputQuantity::kOther);
}
