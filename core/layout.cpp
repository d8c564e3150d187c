#include "core/layout.h"

#include <stdexcept>

namespace rotorad {

std::vector<std::string> multiblade_component_names(int nb) {
  std::vector<std::string> names{"0"};
  if (nb % 2 == 0) names.push_back("d");
  const int n_harmonics = (nb - 1) / 2;  // odd nb: (nb-1)/2; even nb: (nb-2)/2
  for (int n = 1; n <= n_harmonics; ++n) {
    names.push_back(std::to_string(n) + "s");
    names.push_back(std::to_string(n) + "c");
  }
  return names;
}

Layout::Layout(int blade_count, int augmented_states, int tail_surfaces, int blade_accelerometers,
               int fuselage_accelerometers)
    : nb(blade_count),
      nr(kRotorDofTypes * blade_count),
      nx(augmented_states),
      ntheta(kBladeControlTypes * blade_count),
      nu(kFixedControlsBase + tail_surfaces),
      nw(blade_count * (blade_accelerometers + 3)),
      ny(fuselage_accelerometers + 6),
      n_blade_accelerometers(blade_accelerometers),
      n_fuselage_accelerometers(fuselage_accelerometers) {
  if (blade_count < 1) throw std::invalid_argument("Layout: blade count must be positive");
}

const std::vector<std::string>& rotor_dof_type_names() {
  static const std::vector<std::string> n{"flap", "lag", "torsion"};
  return n;
}

const std::vector<std::string>& fixed_dof_names() {
  static const std::vector<std::string> n{"theta_x", "theta_y", "theta_z", "R_mx", "R_my", "R_mz", "psi"};
  return n;
}

const std::vector<std::string>& blade_control_type_names() {
  static const std::vector<std::string> n{"flap_moment", "lag_moment", "pitch"};
  return n;
}

std::vector<std::string> fixed_control_names(int tail_surfaces) {
  std::vector<std::string> n{"theta_0TR", "torque", "gust_x", "gust_y", "gust_z"};
  for (int i = 1; i <= tail_surfaces; ++i) n.push_back("i_TS" + std::to_string(i));
  return n;
}

std::vector<std::string> augmented_state_names(int nx) {
  static const std::vector<std::string> n{"lambda_0", "lambda_1s", "lambda_1c"};
  return std::vector<std::string>(n.begin(), n.begin() + nx);
}

namespace {

// Per-blade names "base_k" (rotating, k from 1) or multiblade names "base_0", "base_1s", ...
std::vector<std::string> blade_names(const std::string& base, int nb, bool nonrotating) {
  std::vector<std::string> out;
  if (nonrotating) {
    for (const auto& c : multiblade_component_names(nb)) out.push_back(base + "_" + c);
  } else {
    for (int k = 1; k <= nb; ++k) out.push_back(base + "_" + std::to_string(k));
  }
  return out;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from, const std::string& suffix = "") {
  for (const auto& s : from) to.push_back(s + suffix);
}

}  // namespace

LayoutNames layout_names(const Layout& L, bool rotor_nr, bool controls_nr, bool outputs_nr) {
  LayoutNames n;
  std::vector<std::string> r;
  for (const auto& t : rotor_dof_type_names()) append(r, blade_names(t, L.nb, rotor_nr));
  append(n.x, r);
  append(n.x, r, "_dot");
  append(n.x, r, "_ddot");
  append(n.x, fixed_dof_names());
  append(n.x, fixed_dof_names(), "_dot");
  append(n.x, fixed_dof_names(), "_ddot");
  append(n.x, augmented_state_names(L.nx));
  append(n.x, augmented_state_names(L.nx), "_dot");
  for (const auto& t : blade_control_type_names()) append(n.x, blade_names(t, L.nb, controls_nr));
  append(n.x, fixed_control_names(L.nu - kFixedControlsBase));

  append(n.e, r, "_eq");
  append(n.e, fixed_dof_names(), "_eq");
  append(n.e, augmented_state_names(L.nx), "_eq");

  for (int a = 1; a <= L.n_blade_accelerometers; ++a) {
    const bool named =
        static_cast<int>(L.blade_accelerometer_names.size()) >= a && !L.blade_accelerometer_names[a - 1].empty();
    append(n.y, blade_names(named ? L.blade_accelerometer_names[a - 1] : "blade_accel" + std::to_string(a), L.nb,
                            outputs_nr));
  }
  append(n.y, blade_names("flap_hinge_moment", L.nb, outputs_nr));
  append(n.y, blade_names("lag_hinge_moment", L.nb, outputs_nr));
  append(n.y, blade_names("torsion_hinge_moment", L.nb, outputs_nr));
  for (int a = 1; a <= L.n_fuselage_accelerometers; ++a) {
    const bool named =
        static_cast<int>(L.fuselage_accelerometer_names.size()) >= a && !L.fuselage_accelerometer_names[a - 1].empty();
    n.y.push_back(named ? L.fuselage_accelerometer_names[a - 1] : "accel_" + std::to_string(a));
  }
  append(n.y, {"u_cg", "v_cg", "w_cg", "p", "q", "r"});
  return n;
}

}  // namespace rotorad
