// The equations are Lagrange's: an independent kinetic and potential energy of the whole
// system (fuselage, hub, blades), built from positions and orientations alone, gives
//   M = d2T/dq'2 (eq. 166-188)  and  E = -(d/dt dT/dq' - dT/dq) - dV/dq
// for every rotor and fixed equation, in vacuum and without springs. Velocities come from
// differentiating positions in time (1-D AD), independently of the model's kinematics.
#include "ad/jacobian.h"
#include "core/multiblade.h"
#include "core/rotation.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

using namespace rotorad;

namespace {

using Dual = AutoDiffN<1>;

// Generalized coordinates q = (r, f) as in X: 3 nb rotor DOF, then the 7 fixed DOF.
struct Energy {
  const Model& model;
  Eigen::VectorXd pitch;  // constant blade pitch controls (rotating)

  // angular velocity from C and dC/dt (both of the same frame in I): w_I = vee(C' C^T)
  static Eigen::Vector3d angular_velocity_I(const Mat3<Dual>& C) {
    Eigen::Matrix3d Cv, Cd;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Cv(i, j) = C(i, j).value();
        Cd(i, j) = C(i, j).derivatives()(0);
      }
    const Eigen::Matrix3d W = Cd * Cv.transpose();
    return Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
  }
  static Eigen::Vector3d velocity(const Vec3<Dual>& p) {
    return Eigen::Vector3d(p(0).derivatives()(0), p(1).derivatives()(0), p(2).derivatives()(0));
  }
  static Eigen::Vector3d value(const Vec3<Dual>& p) {
    return Eigen::Vector3d(p(0).value(), p(1).value(), p(2).value());
  }
  static Eigen::Matrix3d value(const Mat3<Dual>& C) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = C(i, j).value();
    return m;
  }

  // Kinetic energy T(q, q') and potential V(q) (gravity along +z_I).
  void operator()(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double& T, double& V) const {
    const Layout& L = model.layout();
    const auto& p = model.parameters();
    const int nb = L.nb, nr = L.nr;
    VectorX<Dual> s(q.size());
    for (int i = 0; i < q.size(); ++i) s(i) = Dual(q(i), Eigen::Matrix<double, 1, 1>(qd(i)));
    auto fdof = [&](int i) { return s(nr + i); };
    const Mat3<Dual> C_IF =
        rotation_about(Axis::kZ, fdof(2)) * rotation_about(Axis::kY, fdof(1)) * rotation_about(Axis::kX, fdof(0));
    const Vec3<Dual> R(fdof(3), fdof(4), fdof(5));
    const double g = p.environment.gravity;
    T = 0.0;
    V = 0.0;
    auto add_body = [&](double mass, const Vec3<Dual>& p_cg_I, const Mat3<Dual>& C_IX, const Eigen::Matrix3d& I_X) {
      const Eigen::Vector3d v = velocity(p_cg_I);
      const Eigen::Vector3d w_X = value(C_IX).transpose() * angular_velocity_I(C_IX);
      T += 0.5 * mass * v.squaredNorm() + 0.5 * w_X.dot(I_X * w_X);
      V += -mass * g * value(p_cg_I)(2);
    };
    add_body(p.fuselage.mass, Vec3<Dual>(R + C_IF * model.p_mc_F().cast<Dual>()), C_IF, p.fuselage.inertia);
    const Mat3<Dual> C_FH = model.C_FH().cast<Dual>();
    const Vec3<Dual> p_h = R + C_IF * model.p_mh_F().cast<Dual>();
    auto rotor_frame = [&](const Dual& psi_k) {
      using std::cos;
      using std::sin;
      Mat3<Dual> C_HR;
      C_HR << -cos(psi_k), sin(psi_k), Dual(0.0), sin(psi_k), cos(psi_k), Dual(0.0), Dual(0.0), Dual(0.0), Dual(-1.0);
      return Mat3<Dual>(C_IF * C_FH * C_HR);
    };
    add_body(p.rotor.hub_mass, p_h, rotor_frame(fdof(6)), p.rotor.hub_inertia);
    for (int k = 0; k < nb; ++k) {
      const Dual psi_k = fdof(6) + multiblade::blade_azimuth_offset(nb, k);
      const Mat3<Dual> C_IR = rotor_frame(psi_k);
      Mat3<Dual> C = C_IR, C_IL = C_IR;
      for (const ChainRotation& rot : model.hinge_chain()) {
        Dual angle(rot.constant_angle);
        if (rot.source == ChainRotation::Source::kFlap) angle = s(L.blade_index(kFlap, k));
        if (rot.source == ChainRotation::Source::kLag) angle = s(L.blade_index(kLag, k));
        if (rot.source == ChainRotation::Source::kTorsion) angle = s(L.blade_index(kTorsion, k));
        if (rot.source == ChainRotation::Source::kPitchControl) angle = Dual(pitch(k));
        C = C * rotation_about(rot.axis, angle);
        if (rot.ends_first_hinge) C_IL = C;
      }
      const Vec3<Dual> p_e = p_h + p.rotor.first_offset * Vec3<Dual>(C_IR.col(0));
      const Vec3<Dual> p_f = p_e + p.rotor.second_offset * Vec3<Dual>(C_IL.col(0));
      const Vec3<Dual> p_b = p_f + C * p.rotor.blade_cg.cast<Dual>();
      add_body(p.rotor.blade_mass, p_b, C, p.rotor.blade_inertia);
    }
  }

  double kinetic(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    double T, V;
    (*this)(q, qd, T, V);
    return T;
  }
  double potential(const Eigen::VectorXd& q) const {
    double T, V;
    (*this)(q, Eigen::VectorXd::Zero(q.size()), T, V);
    return V;
  }
  // T is quadratic in q': M_ij by polarisation.
  Eigen::MatrixXd mass(const Eigen::VectorXd& q) const {
    const int n = static_cast<int>(q.size());
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    std::vector<double> diag(n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd e = zero;
      e(i) = 1.0;
      diag[i] = kinetic(q, e);
      M(i, i) = 2.0 * diag[i];
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        Eigen::VectorXd e = zero;
        e(i) = e(j) = 1.0;
        M(i, j) = M(j, i) = kinetic(q, e) - diag[i] - diag[j];
      }
    return M;
  }
};

struct Coordinates {
  std::vector<int> q, qd, qdd;  // indices in X
};

Coordinates coordinates(const Layout& L) {
  Coordinates c;
  for (int i = 0; i < L.nr; ++i) {
    c.q.push_back(L.r() + i);
    c.qd.push_back(L.rd() + i);
    c.qdd.push_back(L.rdd() + i);
  }
  for (int i = 0; i < L.nf; ++i) {
    c.q.push_back(L.f() + i);
    c.qd.push_back(L.fd() + i);
    c.qdd.push_back(L.fdd() + i);
  }
  return c;
}

HelicopterParameters lagrange_case(HingeSequence seq) {
  HelicopterParameters p = test::simple_helicopter(3, seq);
  p.environment.gravity = 0.7;
  p.rotor.first_offset = 0.05;
  p.rotor.second_offset = 0.03;
  p.rotor.precone = 0.04;
  p.rotor.cant = seq == HingeSequence::kFlpt || seq == HingeSequence::kLfpt ? -0.3 : 0.2;
  p.rotor.shaft_length = 0.25;
  p.rotor.hub_mass = 2.0;
  p.rotor.hub_inertia = Vec3d(0.3, 0.35, 0.5).asDiagonal();
  p.rotor.blade_cg = Vec3d(0.45, 0.01, -0.005);
  p.rotor.blade_inertia << 0.002, 0.0001, 0.0, 0.0001, 0.08, 0.0002, 0.0, 0.0002, 0.081;
  p.fuselage.shaft_tilt_pitch = -0.05;
  p.fuselage.shaft_tilt_roll = 0.02;
  return p;
}

}  // namespace

TEST_CASE("mass matrix equals the kinetic-energy form and is symmetric positive definite", "[dynamics][physics]") {
  for (const HingeSequence seq : {HingeSequence::kFlpt, HingeSequence::kFplt, HingeSequence::kPflt,
                                  HingeSequence::kLfpt, HingeSequence::kLpft, HingeSequence::kPlft}) {
    const Model model(lagrange_case(seq));
    const Layout& L = model.layout();
    const Eigen::VectorXd X = test::random_state(model, 11u + static_cast<unsigned>(seq), 0.2);
    const Coordinates c = coordinates(L);
    Eigen::VectorXd q(c.q.size());
    for (size_t i = 0; i < c.q.size(); ++i) q(i) = X(c.q[i]);
    const Eigen::MatrixXd M_energy = Energy{model, X.segment(L.theta() + kPitch * L.nb, L.nb)}.mass(q);
    const Eigen::MatrixXd M_ad_full = ad::mass_matrix(model, Representation{}, X);
    const Eigen::MatrixXd M_ad = M_ad_full.topLeftCorner(L.nr + L.nf, L.nr + L.nf);
    INFO("sequence " << to_string(seq));
    CHECK((M_ad - M_ad.transpose()).norm() <= 1e-12 * M_ad.norm());
    CHECK((M_ad - M_energy).norm() <= 1e-10 * M_energy.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (M_ad + M_ad.transpose()));
    CHECK(es.eigenvalues().minCoeff() > 0.0);
  }
}

TEST_CASE("the equations are Lagrange's equations of the energy", "[dynamics][physics]") {
  for (const HingeSequence seq : {HingeSequence::kFlpt, HingeSequence::kLfpt, HingeSequence::kPlft}) {
    const Model model(lagrange_case(seq));
    const Layout& L = model.layout();
    const Coordinates c = coordinates(L);
    for (unsigned seed : {1u, 2u}) {
      const Eigen::VectorXd X = test::random_state(model, seed, 0.2);
      const Energy energy{model, X.segment(L.theta() + kPitch * L.nb, L.nb)};
      const int n = static_cast<int>(c.q.size());
      Eigen::VectorXd q(n), qd(n), qdd(n);
      for (int i = 0; i < n; ++i) {
        q(i) = X(c.q[i]);
        qd(i) = X(c.qd[i]);
        qdd(i) = X(c.qdd[i]);
      }
      const double h = 1e-5;
      const Eigen::MatrixXd M = energy.mass(q);
      const Eigen::MatrixXd M_dot = (energy.mass(q + h * qd) - energy.mass(q - h * qd)) / (2.0 * h);
      Eigen::VectorXd dT_dq(n), dV_dq(n);
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp(i) += h;
        qm(i) -= h;
        dT_dq(i) = (energy.kinetic(qp, qd) - energy.kinetic(qm, qd)) / (2.0 * h);
        dV_dq(i) = (energy.potential(qp) - energy.potential(qm)) / (2.0 * h);
      }
      const Eigen::VectorXd expected = -(M * qdd + M_dot * qd - dT_dq) - dV_dq;
      Eigen::VectorXd Xz = X;
      Xz(L.u() + kTorque) = 0.0;
      Eigen::VectorXd E, Y;
      ad::evaluate_double(model, Representation{}, Xz, E, Y);
      const Eigen::VectorXd actual = E.head(L.nr + L.nf);
      INFO("sequence " << to_string(seq) << " seed " << seed);
      INFO("expected " << expected.transpose());
      INFO("actual   " << actual.transpose());
      CHECK((actual - expected).norm() <= 1e-6 * (expected.norm() + M.norm()));
    }
  }
}
