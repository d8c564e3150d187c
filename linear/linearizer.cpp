#include "linear/linearizer.h"

#include "core/case_error.h"
#include "ad/jacobian.h"
#include "ad/second_order.h"
#include "core/layout.h"
#include "core/multiblade.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace rotorad::linear {

int index_of(const std::vector<Signal>& signals, const std::string& name) {
  for (size_t i = 0; i < signals.size(); ++i)
    if (signals[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

struct Units {
  std::string length, force, time;
};

Units units_of(UnitSystem u) {
  switch (u) {
    case UnitSystem::kFtSlugS: return {"ft", "lb", "s"};
    case UnitSystem::kSI: return {"m", "N", "s"};
    case UnitSystem::kNondimensional: return {"R", "M_b Omega^2 R", "1/Omega"};
  }
  return {"?", "?", "?"};
}

}  // namespace

Representation Linearizer::representation() const {
  Representation rep;
  rep.rotor_nonrotating = frame_ == Frame::kNonrotating;
  rep.outputs_nonrotating = frame_ == Frame::kNonrotating;
  rep.controls_nonrotating = true;
  return rep;
}

Linearizer::Linearizer(const Model& model, const Selection& s, Frame frame) : model_(&model), frame_(frame) {
  const Layout& L = model.layout();
  const Representation rep = representation();
  const auto names = layout_names(L, rep.rotor_nonrotating, rep.controls_nonrotating, rep.outputs_nonrotating);
  const Units un = units_of(model.parameters().units);
  const std::string rotor_frame = frame == Frame::kNonrotating ? "nonrotating" : "rotating";
  const std::string rate = "/" + un.time;
  sel_ = state_selection(L, s, "linearization", {});

  auto signal_of = [&](int xi) {
    Signal sg;
    sg.name = names.x[xi];
    const bool is_rate =
        (xi >= L.rd() && xi < L.rdd()) || (xi >= L.fd() && xi < L.fdd()) || (xi >= L.xd() && xi < L.theta());
    if (xi < L.f()) {
      sg.unit = is_rate ? "rad" + rate : "rad";
      sg.frame = rotor_frame;
    } else if (xi < L.x()) {
      const int i = (xi - L.f()) % L.nf;
      const bool translation = i >= kRmx && i <= kRmz;
      sg.unit = translation ? (is_rate ? un.length + rate : un.length) : (is_rate ? "rad" + rate : "rad");
      sg.frame = translation ? "inertial" : i == kPsi ? "rotor" : "euler";
    } else if (xi < L.theta()) {
      sg.unit = is_rate ? "1" + rate : "1";
      sg.frame = "disk";
    } else if (xi < L.u()) {
      sg.unit = "rad";
      sg.frame = "nonrotating";
    } else {
      const int i = xi - L.u();
      sg.unit = i == kTorque ? un.force + "-" + un.length : (i >= kGustX && i <= kGustZ) ? un.length + rate : "rad";
      sg.frame = (i >= kGustX && i <= kGustZ) ? "inertial" : "control";
    }
    return sg;
  };
  for (int xi : sel_.q) states_.push_back(signal_of(xi));
  for (int xi : sel_.v) states_.push_back(signal_of(xi));
  for (int xi : sel_.x) states_.push_back(signal_of(xi));
  for (int xi : sel_.u) inputs_.push_back(signal_of(xi));
  const int blade_outputs = L.nw;
  for (int i = 0; i < L.size_y(); ++i) {
    Signal sg;
    sg.name = names.y[i];
    if (i < blade_outputs) {
      const bool accel = i < L.n_blade_accelerometers * L.nb;
      sg.unit = accel ? un.length + "/" + un.time + "^2" : un.force + "-" + un.length;
      sg.frame = rotor_frame;
    } else {
      const int j = i - L.y();
      if (j < L.n_fuselage_accelerometers)
        sg.unit = un.length + "/" + un.time + "^2";
      else if (j < L.n_fuselage_accelerometers + 3)
        sg.unit = un.length + rate;
      else
        sg.unit = "rad" + rate;
      sg.frame = "body";
    }
    outputs_.push_back(sg);
  }
}

Eigen::VectorXd Linearizer::from_rotating(const Eigen::VectorXd& XR) const {
  if (frame_ == Frame::kRotating) return XR;
  return nonrotating_map(XR, XR);
}

Eigen::VectorXd Linearizer::from_rotating_tangent(const Eigen::VectorXd& XR, const Eigen::VectorXd& dXR) const {
  const Layout& L = model_->layout();
  if (dXR.size() != XR.size()) throw std::invalid_argument("from_rotating_tangent: sizes differ");
  if (frame_ == Frame::kRotating) return dXR;
  if (dXR(L.f() + kPsi) != 0.0 || dXR(L.fd() + kPsi) != 0.0 || dXR(L.fdd() + kPsi) != 0.0)
    throw std::invalid_argument("from_rotating_tangent: the tangent moves the azimuth or the rotor speed");
  return nonrotating_map(XR, dXR);
}

Eigen::VectorXd Linearizer::nonrotating_map(const Eigen::VectorXd& XR, const Eigen::VectorXd& in) const {
  const Layout& L = model_->layout();
  Eigen::VectorXd X = in;
  const int nb = L.nb;
  const double psi = XR(L.f() + kPsi), w = XR(L.fd() + kPsi), wd = XR(L.fdd() + kPsi);
  // T_RN and its azimuth derivatives at the blade azimuths (eq. 194-197)
  Eigen::MatrixXd T(nb, nb), dT(nb, nb), ddT(nb, nb);
  for (int k = 0; k < nb; ++k) {
    Eigen::RowVectorXd row(nb), drow(nb), ddrow(nb);
    multiblade::transform_row(nb, psi + multiblade::blade_azimuth_offset(nb, k), &row, &drow, &ddrow, k);
    T.row(k) = row, dT.row(k) = drow, ddT.row(k) = ddrow;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(T);
  for (int t = 0; t < kRotorDofTypes; ++t) {
    const Eigen::VectorXd xR = in.segment(L.r() + t * nb, nb), xRd = in.segment(L.rd() + t * nb, nb),
                          xRdd = in.segment(L.rdd() + t * nb, nb);
    // inverting x_R = T x_N, x_R' = T x_N' + w dT x_N, x_R'' = T x_N'' + 2 w dT x_N' + (wd dT + w^2 ddT) x_N
    // (linear in the rotor DOF for the azimuth and speed held)
    const Eigen::VectorXd xN = lu.solve(xR);
    const Eigen::VectorXd xNd = lu.solve(xRd - w * dT * xN);
    const Eigen::VectorXd xNdd = lu.solve(xRdd - 2.0 * w * dT * xNd - (wd * dT + w * w * ddT) * xN);
    X.segment(L.r() + t * nb, nb) = xN;
    X.segment(L.rd() + t * nb, nb) = xNd;
    X.segment(L.rdd() + t * nb, nb) = xNdd;
  }
  return X;
}

Eigen::VectorXd Linearizer::state_of(const Eigen::VectorXd& X) const {
  Eigen::VectorXd z(sel_.q.size() + sel_.v.size() + sel_.x.size());
  int k = 0;
  for (int i : sel_.q) z(k++) = X(i);
  for (int i : sel_.v) z(k++) = X(i);
  for (int i : sel_.x) z(k++) = X(i);
  return z;
}

namespace {

// A non-finite derivative is an error naming the first equation or output and the input where
// it arose, never a number in A, B, C or D.
[[noreturn]] void throw_not_finite(const Layout& L, const Representation& rep, const std::vector<int>& columns,
                                   const Eigen::MatrixXd& dE, const Eigen::MatrixXd& dY) {
  const auto names = layout_names(L, rep.rotor_nonrotating, true, rep.outputs_nonrotating);
  for (const auto* m : {&dE, &dY})
    for (Eigen::Index i = 0; i < m->rows(); ++i)
      for (Eigen::Index j = 0; j < m->cols(); ++j)
        if (!std::isfinite((*m)(i, j)))
          throw OperationFailed("linearization: d" + (m == &dE ? names.e[i] : names.y[i]) + "/d" + names.x[columns[j]] +
                                " is not finite (" + std::to_string((*m)(i, j)) + ") at this state");
  throw OperationFailed("linearization: a derivative is not finite");
}

}  // namespace

std::vector<int> Linearizer::columns() const {
  std::vector<int> columns;
  for (const auto* block : {&sel_.q, &sel_.v, &sel_.x, &sel_.u, &sel_.a, &sel_.xd})
    columns.insert(columns.end(), block->begin(), block->end());
  return columns;
}

StateSpace Linearizer::linearize(const Eigen::VectorXd& X, Derivatives d, double step) const {
  if (d == Derivatives::kAD) return linear_model(jacobian_at(X));
  const Layout& L = model_->layout();
  if (X.size() != L.size_x()) throw std::invalid_argument("linearize: X has the wrong size");
  const Representation rep = representation();
  const std::vector<int> cols = columns();
  Eigen::MatrixXd dE, dY;
  std::vector<double> h(cols.size());
  for (size_t j = 0; j < cols.size(); ++j) h[j] = step * (1.0 + std::abs(X(cols[j])));
  ad::central_difference(*model_, rep, X, cols, h, dE, dY);
  return assemble(X, cols, dE, dY, nullptr, nullptr, nullptr);
}

Linearizer::JacobianAt Linearizer::jacobian_at(const Eigen::VectorXd& X) const {
  const Layout& L = model_->layout();
  if (X.size() != L.size_x()) throw std::invalid_argument("linearize: X has the wrong size");
  JacobianAt J;
  J.X = X;
  ad::jacobian(*model_, representation(), X, columns(), J.dE, J.dY);
  return J;
}

StateSpace Linearizer::linear_model(const JacobianAt& J) const {
  return assemble(J.X, columns(), J.dE, J.dY, nullptr, nullptr, nullptr);
}

void Linearizer::require_finite(const JacobianAt& J) const {
  if (!J.dE.allFinite() || !J.dY.allFinite())
    throw_not_finite(model_->layout(), representation(), columns(), J.dE, J.dY);
}

bool Linearizer::same_layout(const Model& other) const {
  const Layout &L = model_->layout(), &O = other.layout();
  return O.size_x() == L.size_x() && O.size_e() == L.size_e() && O.size_y() == L.size_y();
}

Linearizer::Blocks Linearizer::split(const Eigen::MatrixXd& J) const {
  const int nq = static_cast<int>(sel_.q.size()), nv = static_cast<int>(sel_.v.size()),
            nx = static_cast<int>(sel_.x.size());
  const int nz = nq + nv + nx, nu = static_cast<int>(sel_.u.size()), neq = static_cast<int>(sel_.equations.size());
  Blocks b;
  b.Ez.resize(neq, nz), b.Eu.resize(neq, nu), b.Macc.resize(neq, nv + nx);
  for (int r = 0; r < neq; ++r) {
    // (a row of a matrix without columns, e.g. Eu without inputs, is a null pointer plus an
    // offset: undefined behaviour, UBSan in the fuzzing run)
    const auto row = J.row(sel_.equations[r]);
    if (nz > 0) b.Ez.row(r) = row.segment(0, nz);
    if (nu > 0) b.Eu.row(r) = row.segment(nz, nu);
    if (nv + nx > 0) b.Macc.row(r) = row.segment(nz + nu, nv + nx);
  }
  return b;
}

Eigen::FullPivLU<Eigen::MatrixXd> Linearizer::factor_mass(const Eigen::MatrixXd& Macc) const {
  const int n = static_cast<int>(sel_.v.size() + sel_.x.size());
  // (no factorisation of an empty block: Eigen's FullPivLU takes the norm of the empty matrix,
  // undefined behaviour; found by the fuzz target under the sanitizer build)
  Eigen::FullPivLU<Eigen::MatrixXd> lu;
  if (n > 0) lu.compute(Macc);
  if (n > 0 && lu.rank() < n) {
    const Representation rep = representation();
    const auto names = layout_names(model_->layout(), rep.rotor_nonrotating, true, rep.outputs_nonrotating);
    std::vector<std::string> acc;
    for (const auto* block : {&sel_.a, &sel_.xd})
      for (int i : *block) acc.push_back(names.x[i]);
    check_mass_matrix(Macc, acc, "linearization");
  }
  return lu;
}

StateSpace Linearizer::assemble(const Eigen::VectorXd& X, const std::vector<int>& cols, const Eigen::MatrixXd& dE,
                                const Eigen::MatrixXd& dY, const std::vector<Eigen::MatrixXd>* dE_t,
                                const std::vector<Eigen::MatrixXd>* dY_t,
                                std::vector<StateSpaceTangent>* tangents) const {
  const Layout& L = model_->layout();
  const Representation rep = representation();
  if (!dE.allFinite() || !dY.allFinite()) throw_not_finite(L, rep, cols, dE, dY);
  if (dE_t)
    for (size_t t = 0; t < dE_t->size(); ++t)
      if (!(*dE_t)[t].allFinite() || !(*dY_t)[t].allFinite()) throw_not_finite(L, rep, cols, (*dE_t)[t], (*dY_t)[t]);
  const int nq = static_cast<int>(sel_.q.size()), nv = static_cast<int>(sel_.v.size()),
            nx = static_cast<int>(sel_.x.size());
  const int nz = nq + nv + nx, nu = static_cast<int>(sel_.u.size());
  const Blocks J = split(dE);
  const Eigen::MatrixXd &Ez = J.Ez, &Eu = J.Eu;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu = factor_mass(J.Macc);
  // Eigen's solve on an empty block (no inputs, or no rate states) binds a reference to the
  // null data pointer of the empty matrix (undefined behaviour, UBSan): the answer is empty.
  const auto solve = [&lu, n = nv + nx](const Eigen::MatrixXd& rhs) -> Eigen::MatrixXd {
    if (n == 0 || rhs.cols() == 0) return Eigen::MatrixXd::Zero(n, rhs.cols());
    return -lu.solve(rhs);
  };
  const Eigen::MatrixXd lower_z = solve(Ez), lower_u = solve(Eu);
  StateSpace ss;
  ss.frame = to_string(frame_);
  ss.azimuth = X(L.f() + kPsi);
  ss.states = states_, ss.inputs = inputs_, ss.outputs = outputs_;
  ss.A = Eigen::MatrixXd::Zero(nz, nz);
  ss.B = Eigen::MatrixXd::Zero(nz, nu);
  for (int i = 0; i < nq; ++i) ss.A(i, nq + sel_.q_in_v[i]) = 1.0;  // q' = v
  // (a block of B without inputs starts at a null data pointer plus nq rows: undefined
  // behaviour, clang's UBSan replaying the fuzz corpus; B is already its empty answer)
  ss.A.bottomRows(nv + nx) = lower_z;
  if (nu > 0) ss.B.bottomRows(nv + nx) = lower_u;
  const Eigen::MatrixXd Yz = dY.leftCols(nz), Yu = dY.middleCols(nz, nu), Yacc = dY.rightCols(nv + nx);
  ss.C = Yz + Yacc * lower_z;
  ss.D = Yu + Yacc * lower_u;
  if (tangents && dE_t) {
    // lower = -M^-1 E: d lower = -M^-1 (dE + dM lower); C = Y_z + Y_acc lower: dC = dY_z + dY_acc lower + Y_acc d lower
    tangents->assign(dE_t->size(), StateSpaceTangent{});
    for (size_t t = 0; t < dE_t->size(); ++t) {
      const Blocks dJ = split((*dE_t)[t]);
      const Eigen::MatrixXd &dEz = dJ.Ez, &dEu = dJ.Eu, &dMacc = dJ.Macc;
      const Eigen::MatrixXd dlower_z = solve(dEz + dMacc * lower_z), dlower_u = solve(dEu + dMacc * lower_u);
      StateSpaceTangent& d = (*tangents)[t];
      d.A = Eigen::MatrixXd::Zero(nz, nz);  // (q' = v is constant)
      d.B = Eigen::MatrixXd::Zero(nz, nu);
      d.A.bottomRows(nv + nx) = dlower_z;
      if (nu > 0) d.B.bottomRows(nv + nx) = dlower_u;
      const Eigen::MatrixXd& dYt = (*dY_t)[t];
      const Eigen::MatrixXd dYz = dYt.leftCols(nz), dYu = dYt.middleCols(nz, nu), dYacc = dYt.rightCols(nv + nx);
      d.C = dYz + dYacc * lower_z + Yacc * dlower_z;
      d.D = dYu + dYacc * lower_u + Yacc * dlower_u;
    }
  }
  return ss;
}

}  // namespace rotorad::linear
