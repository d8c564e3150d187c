// AD Jacobians of (E, Y) against central differences on random states of every built-in
// case, every column of X, in rotating and nonrotating coordinates: agreement to the
// truncation level of the differences (checked by halving the step).
#include "ad/jacobian.h"
#include "io/model_from_case.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <numeric>

using namespace rotorad;

namespace {

void check_case(const std::string& name, const Representation& rep, unsigned seed) {
  const Case c = load_case(name);
  const Model model = build_model(c);
  const Layout& L = model.layout();
  const Eigen::VectorXd X = test::random_state(model, seed, 0.08);
  std::vector<int> columns(L.size_x());
  std::iota(columns.begin(), columns.end(), 0);
  std::vector<double> steps(columns.size());
  for (size_t j = 0; j < columns.size(); ++j) steps[j] = 1e-5 * (1.0 + std::abs(X(columns[j])));
  Eigen::MatrixXd dE, dY, fE, fY, fE2, fY2;
  ad::jacobian(model, rep, X, columns, dE, dY);
  ad::central_difference(model, rep, X, columns, steps, fE, fY);
  for (auto& h : steps) h *= 0.5;
  ad::central_difference(model, rep, X, columns, steps, fE2, fY2);
  Eigen::MatrixXd J(dE.rows() + dY.rows(), dE.cols()), F(J.rows(), J.cols()), F2(J.rows(), J.cols());
  J << dE, dY;
  F << fE, fY;
  F2 << fE2, fY2;
  REQUIRE(J.allFinite());
  // Per entry: the AD value lies within the difference between the two FD estimates (their
  // truncation error estimate, times a safety factor) plus round-off relative to the row.
  int bad = 0;
  double worst = 0.0;
  for (int i = 0; i < J.rows(); ++i) {
    const double row_scale = J.row(i).cwiseAbs().maxCoeff();
    for (int j = 0; j < J.cols(); ++j) {
      const double err = std::abs(J(i, j) - F2(i, j));
      const double allowed = 10.0 * std::abs(F(i, j) - F2(i, j)) + 1e-7 * row_scale + 1e-9;
      worst = std::max(worst, err / (row_scale + 1e-9));
      if (err > allowed) {
        if (bad < 5) {
          WARN(name << ": d(" << i << ")/d(" << test::x_name(model, j) << ") AD " << J(i, j) << " FD " << F2(i, j)
                    << " FD(2h) " << F(i, j));
        }
        ++bad;
      }
    }
  }
  INFO(name << (rep.rotor_nonrotating ? " nonrotating" : " rotating") << ": worst relative " << worst);
  CHECK(bad == 0);
  CHECK(worst < 1e-6);
}

}  // namespace

TEST_CASE("AD Jacobians agree with central differences on every built-in case", "[ad][derivatives]") {
  Representation nonrot;
  nonrot.rotor_nonrotating = nonrot.controls_nonrotating = nonrot.outputs_nonrotating = true;
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    check_case(name, Representation{}, 7u);
    check_case(name, nonrot, 8u);
  }
}

TEST_CASE("the AD driver gives the same values as the double evaluation", "[ad]") {
  const Model model = build_model(load_case("uh60a"));
  const Eigen::VectorXd X = test::random_state(model, 3u, 0.05);
  Eigen::VectorXd E, Y, Ea, Ya;
  ad::evaluate_double(model, Representation{}, X, E, Y);
  Eigen::MatrixXd dE, dY;
  ad::jacobian(model, Representation{}, X, {0, 5, 17}, dE, dY, &Ea, &Ya);
  CHECK((E - Ea).norm() <= 1e-13 * E.norm());
  CHECK((Y - Ya).norm() <= 1e-13 * Y.norm());
}

TEST_CASE("the split of AD passes (16 wide, the rest 8 wide) equals one dynamic-size pass", "[ad]") {
  // ad::chunk_split puts a remainder of at most 8 columns in an 8-wide pass; every split must
  // give the same derivatives as the dynamic AutoDiffScalar, which carries all columns at once.
  if (ad::widest_chunk() == 16) {
    CHECK(ad::chunk_split(23) == 16);
    CHECK(ad::chunk_passes(23) == 2);
    CHECK(ad::chunk_split(16) == 16);
    CHECK(ad::chunk_passes(16) == 1);
    CHECK(ad::chunk_split(7) == 0);
    CHECK(ad::chunk_passes(7) == 1);
    CHECK(ad::chunk_split(25) == 25);  // a remainder of 9 takes a second 16-wide pass
    CHECK(ad::chunk_passes(25) == 2);
    CHECK(ad::chunk_passes(40) == 3);  // 16 + 16 + 8
  } else {
    CHECK(ad::chunk_split(23) == 23);
    CHECK(ad::chunk_passes(23) == 3);
  }
  const Model model = build_model(load_case("uh60a"));
  const Eigen::VectorXd X = test::random_state(model, 5u, 0.05);
  for (int n : {1, 7, 8, 16, 23, 25, 40}) {
    std::vector<int> columns(n);
    for (int j = 0; j < n; ++j) columns[j] = (3 * j + 1) % model.layout().size_x();
    Eigen::MatrixXd dE, dY, dE0, dY0;
    Eigen::VectorXd E, Y, E0, Y0;
    ad::jacobian(model, Representation{}, X, columns, dE, dY, &E, &Y);
    ad::jacobian_with_chunk(0, model, Representation{}, X, columns, dE0, dY0, &E0, &Y0);
    INFO(n << " columns");
    CHECK((dE - dE0).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + dE0.cwiseAbs().maxCoeff()));
    CHECK((dY - dY0).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + dY0.cwiseAbs().maxCoeff()));
    CHECK((E - E0).norm() <= 1e-13 * (1.0 + E0.norm()));
    CHECK((Y - Y0).norm() <= 1e-13 * (1.0 + Y0.norm()));
  }
}

TEST_CASE("every built-in case gives a symmetric positive definite mass matrix", "[ad][dynamics]") {
  // Over the DOF the case's operations select (the full set can be singular by design: the
  // UH-60A and Bousman blades have no torsion inertia, and with e = 0 the collective lag of the
  // Table 8 rotor is the rotor azimuth itself), plus all translations and rotations.
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    Case c = load_case(name);
    c.helicopter.rotor.aero.apparent_mass = false;  // apparent mass is not a Lagrangian mass
    const Model model = build_model(c);
    const Layout& L = model.layout();
    std::vector<int> dofs;
    for (int type : c.trim.selection.rotor_dofs)
      for (int k = 0; k < L.nb; ++k) dofs.push_back(L.blade_index(type, k));
    for (int i = 0; i < 6; ++i) dofs.push_back(L.nr + i);
    for (unsigned seed : {1u, 2u}) {
      const Eigen::VectorXd X = test::random_state(model, seed, 0.1);
      const Eigen::MatrixXd M = ad::mass_matrix(model, Representation{}, X);
      const int n = static_cast<int>(dofs.size());
      Eigen::MatrixXd Mq(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Mq(i, j) = M(dofs[i], dofs[j]);
      INFO(name);
      CHECK((Mq - Mq.transpose()).norm() <= 1e-12 * Mq.norm());
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Mq + Mq.transpose()));
      CHECK(es.eigenvalues().minCoeff() > 1e-8 * es.eigenvalues().maxCoeff());
      const Eigen::MatrixXd Mfull = M.topLeftCorner(L.nr + L.nf, L.nr + L.nf);
      CHECK((Mfull - Mfull.transpose()).norm() <= 1e-12 * Mfull.norm());
      // the inflow block is M_I / Omega and decoupled from the accelerations (eq. 184)
      if (L.nx == 3) {
        CHECK(M(L.nr + L.nf, L.nr + L.nf) == Approx(model.inflow_m0() / c.helicopter.rotor.omega));
        CHECK(M.bottomLeftCorner(3, L.nr + L.nf).norm() == Approx(0.0).margin(1e-12));
      }
    }
  }
}
