#include "trim/moment_budget.h"

#include "core/units.h"
#include "core/helicopter.h"
#include "core/layout.h"
#include "core/rotation.h"
#include "trim/harmonic_balance.h"

#include <cmath>

namespace rotorad::trim {

namespace {

using units::kPi;

// A body load (moment about m) as a budget line about the c.g.: M_c = M_m - p_mc x F.
BudgetEntry about_cg(const std::string& name, const BodyLoad<double>& load, const Eigen::Vector3d& p_mc_F) {
  return {name, load.force_F, load.moment_m_F - p_mc_F.cross(load.force_F)};
}

void accumulate(std::vector<BudgetEntry>& sum, const std::vector<BudgetEntry>& add, double w) {
  if (sum.empty()) {
    sum = add;
    for (auto& e : sum) e.force_F *= w, e.moment_F *= w;
    return;
  }
  for (size_t i = 0; i < add.size(); ++i) {
    sum[i].force_F += w * add[i].force_F;
    sum[i].moment_F += w * add[i].moment_F;
  }
}

}  // namespace

const BudgetEntry* find_entry(const std::vector<BudgetEntry>& entries, const std::string& name) {
  for (const auto& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

MomentBudget moment_budget(const HarmonicBalance& hb, const Eigen::VectorXd& V) {
  const Model& model = hb.model();
  const Layout& L = model.layout();
  const auto& P = model.parameters();
  MomentBudget b;
  b.p_mc_F = model.p_mc_F();
  b.units = to_string(P.units);
  const int M = hb.azimuth_points();
  b.azimuth_points = M;
  Eigen::VectorXd E(L.size_e()), Y(L.size_y());
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();
  for (int m = 0; m < M; ++m) {
    // the same azimuths and states as HarmonicBalance::residual, so the averages are the trim's
    const Eigen::VectorXd X = hb.state_at(V, 2.0 * kPi * m / M);
    RotorSummary<double> s;
    evaluate<double>(model, HarmonicBalance::representation(), X, E, Y, &s);
    const ComponentLoads<double>& ld = s.loads;
    std::vector<BudgetEntry> c{about_cg("main_rotor", ld.main_rotor, b.p_mc_F),
                               about_cg("fuselage_aero", ld.fuselage_aero, b.p_mc_F)};
    for (int j = 0; j < ld.tail_surface_count; ++j)
      c.push_back(about_cg(P.tail_surfaces[j].name, ld.tail_surfaces[j], b.p_mc_F));
    c.push_back(about_cg("tail_rotor", ld.tail_rotor, b.p_mc_F));
    c.push_back(about_cg("gravity", ld.fuselage_gravity, b.p_mc_F));
    c.push_back(about_cg("inertia", ld.fuselage_inertia, b.p_mc_F));
    c.push_back(about_cg("mount", ld.mount, b.p_mc_F));
    accumulate(b.components, c, 1.0 / M);
    accumulate(
        b.main_rotor_parts,
        {about_cg("aerodynamic", ld.main_rotor_aero, b.p_mc_F), about_cg("gravity", ld.main_rotor_gravity, b.p_mc_F),
         about_cg("inertia", ld.main_rotor_inertia, b.p_mc_F)},
        1.0 / M);
    b.hub_moment_F += ld.hub_moment_F / M;
    b.hinge_offset_moment_F += ld.hinge_offset_moment_F / M;
    theta = X.segment<3>(L.f());  // the attitude does not change over the revolution
  }
  b.total.name = "total";
  for (const auto& e : b.components) b.total.force_F += e.force_F, b.total.moment_F += e.moment_F;
  // eq. 8-13: E_moment = S^T L_total (about m), E_force = C_IF Q_total, linear in the loads
  const Eigen::Matrix3d C_IF =
      rotation_about(Axis::kZ, theta(2)) * rotation_about(Axis::kY, theta(1)) * rotation_about(Axis::kX, theta(0));
  const double cx = std::cos(theta(0)), sx = std::sin(theta(0)), cy = std::cos(theta(1)), sy = std::sin(theta(1));
  Eigen::Matrix3d S;
  S << 1.0, 0.0, -sy, 0.0, cx, sx * cy, 0.0, -sx, cx * cy;  // eq. 171, as in core/helicopter.cpp
  b.residual_moment = S.transpose() * (b.total.moment_F + b.p_mc_F.cross(b.total.force_F));
  b.residual_force = C_IF * b.total.force_F;
  return b;
}

}  // namespace rotorad::trim
