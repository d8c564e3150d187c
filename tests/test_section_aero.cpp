// Quasi-steady Greenberg section loads: classical limits and the two reverse-flow
// formulations.
#include "core/section_aero_greenberg.h"

#include <catch2/catch.hpp>

using namespace rotorad;

namespace {

GreenbergSection section(double torsion_axis, ReverseFlow rf, bool apparent_mass = false) {
  GreenbergSection s;
  s.p.lift_slope = 6.0;
  s.p.semichord = 0.1;
  s.p.torsion_axis = torsion_axis;
  s.p.drag = {0.0, 0.0, 0.0};
  s.p.reverse_flow = rf;
  s.p.apparent_mass = apparent_mass;
  s.density = 1.2;
  return s;
}

SectionFlow<double> flow(double ut, double uz, double rate = 0.0, double accel = 0.0, double wdot = 0.0) {
  SectionFlow<double> f;
  f.u_tangential = ut;
  f.u_normal = uz;
  f.u_radial = 0.0;
  f.pitch_rate = rate;
  f.pitch_accel = accel;
  f.w_dot = wdot;
  return f;
}

}  // namespace

TEST_CASE("steady lift is rho a b U w and acts at the quarter chord", "[aero]") {
  // forward flow, small angle: L = rho a b U_T U_z (= 1/2 rho U^2 c a alpha); with the axis at
  // the midchord (a = 0) the quarter-chord lift gives a nose-up moment L b/2
  const auto s = section(0.0, ReverseFlow::kMirrored);
  const double U = 50.0, w = 0.5;
  const SectionLoads<double> l = s(flow(U, w));
  const double L = 1.2 * 6.0 * 0.1 * U * w;
  const double speed = std::hypot(U, w);
  CHECK(l.force_z == Approx(L * U / speed));
  CHECK(l.force_y == Approx(L * w / speed));  // lift tilted forward by the inflow angle
  CHECK(l.moment_x == Approx(0.1 * 0.5 * 1.2 * 6.0 * 0.1 * U * w));
  // axis at the quarter chord (a = -1/2): no circulatory moment
  CHECK(section(-0.5, ReverseFlow::kMirrored)(flow(U, w)).moment_x == Approx(0.0).margin(1e-12));
}

TEST_CASE("pitch rate acts through the three-quarter-chord velocity", "[aero]") {
  const auto s = section(0.2, ReverseFlow::kMirrored);
  const double U = 40.0, rate = 2.0;
  const SectionLoads<double> l = s(flow(U, 0.0, rate));
  const double b = 0.1, a = 0.2;
  const double Q = b * (0.5 - a) * rate;
  CHECK(l.force_z == Approx(1.2 * 6.0 * b * U * Q).epsilon(1e-6));
}

TEST_CASE("mirrored reverse flow is forward flow of the mirrored section", "[aero][reverse-flow]") {
  // flow from the trailing edge over a section with axis a equals forward flow over the
  // section with axis -a, nose-up pitch motions and moments reversed, chordwise force reversed
  const double a = 0.3;
  for (const bool am : {false, true}) {
    const auto rev = section(a, ReverseFlow::kMirrored, am);
    const auto fwd_mirror = section(-a, ReverseFlow::kMirrored, am);
    const SectionLoads<double> r = rev(flow(-30.0, 0.8, 1.5, 20.0, 3.0));
    const SectionLoads<double> f = fwd_mirror(flow(30.0, 0.8, -1.5, -20.0, 3.0));
    CHECK(r.force_z == Approx(f.force_z).epsilon(1e-12));
    CHECK(r.force_y == Approx(-f.force_y).epsilon(1e-12));
    CHECK(r.moment_x == Approx(-f.moment_x).epsilon(1e-12));
  }
}

TEST_CASE("the sign-omitted formulation differs only in reverse flow", "[aero][reverse-flow]") {
  const auto mirrored = section(0.0, ReverseFlow::kMirrored);
  const auto omitted = section(0.0, ReverseFlow::kSignOmitted);
  const SectionFlow<double> forward = flow(30.0, 0.8, 1.5);
  CHECK(mirrored(forward).moment_x == Approx(omitted(forward).moment_x));
  CHECK(mirrored(forward).force_z == Approx(omitted(forward).force_z));
  const SectionFlow<double> reverse = flow(-30.0, 0.8, 1.5);
  // in reverse flow the mirrored section's aerodynamic centre sits b/2 behind the midchord
  // axis: nose-down moment; the sign-omitted one keeps it ahead: nose-up
  CHECK(mirrored(reverse).moment_x < 0.0);
  CHECK(omitted(reverse).moment_x > 0.0);
  CHECK(mirrored(reverse).moment_x == Approx(-omitted(reverse).moment_x).epsilon(0.2));
}

TEST_CASE("lift from upward air is upward in forward and reverse flow; drag follows the wind", "[aero]") {
  auto s = section(0.0, ReverseFlow::kMirrored);
  s.p.drag = {0.02, 0.0, 0.0};
  for (const double ut : {30.0, -30.0}) {
    const SectionLoads<double> l = s(flow(ut, 1.0));
    CHECK(l.force_z > 0.0);
  }
  const SectionLoads<double> d = s(flow(30.0, 0.0));
  CHECK(d.force_y == Approx(-1.2 * 0.1 * 30.0 * 30.0 * 0.02));    // drag toward the trailing edge
  CHECK(s(flow(0.0, 0.0)).force_z == Approx(0.0).margin(1e-12));  // finite at zero speed
}
