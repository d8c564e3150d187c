#include "linear/reduced_models.h"
#include "core/case_error.h"
#include "core/units.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace rotorad::linear {

namespace {

using units::kDegPerRad;

bool is_fast(const Signal& s) { return s.frame == "rotating" || s.frame == "nonrotating" || s.frame == "disk"; }

// The kept (fuselage) and reduced (rotor and inflow) states of a quasi-static reduction.
void split_states(const StateSpace& m, std::vector<int>& kept, std::vector<int>& reduced) {
  for (int i = 0; i < static_cast<int>(m.states.size()); ++i) (is_fast(m.states[i]) ? reduced : kept).push_back(i);
}

Eigen::MatrixXd pick(const Eigen::MatrixXd& M, const std::vector<int>& rows, const std::vector<int>& cols) {
  Eigen::MatrixXd out(rows.size(), cols.size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < cols.size(); ++j) out(i, j) = M(rows[i], cols[j]);
  return out;
}

// M^-1 b for a real M (lu) and complex b (its real and imaginary parts).
Eigen::MatrixXcd solve_complex(const Eigen::FullPivLU<Eigen::MatrixXd>& lu, const Eigen::MatrixXcd& b) {
  using cd = std::complex<double>;
  const Eigen::MatrixXd re = b.real(), im = b.imag();
  return lu.solve(re).cast<cd>() + cd(0.0, 1.0) * lu.solve(im).cast<cd>();
}

// Which states (eq. 239) and outputs give body8's nine body-axis states, in the order
// (u, w, q, theta, v, p, phi, r, psi).
struct Body8Transform {
  Eigen::MatrixXd T;            // body-axis states = T quasi-static states
  std::vector<int> output_row;  // the output each row of T is, or -1 for a state
};
Body8Transform body8_transform(const StateSpace& m) {
  const char* needed[] = {"theta_x",     "theta_y",  "theta_z",  "theta_x_dot", "theta_y_dot",
                          "theta_z_dot", "R_mx_dot", "R_my_dot", "R_mz_dot"};
  if (m.states.size() != 9)
    throw InvalidInput(
        "body8: the quasi-static model must have the nine fuselage states "
        "(Euler angles, their rates, R_m rates); it has " +
        std::to_string(m.states.size()));
  for (const char* n : needed)
    if (index_of(m.states, n) < 0) throw InvalidInput(std::string("body8: state ") + n + " missing");
  struct Row {
    const char* output;
    const char* state;
  };
  const Row rows[] = {{"u_cg", nullptr}, {"w_cg", nullptr},    {"q", nullptr}, {nullptr, "theta_y"}, {"v_cg", nullptr},
                      {"p", nullptr},    {nullptr, "theta_x"}, {"r", nullptr}, {nullptr, "theta_z"}};
  Body8Transform b{Eigen::MatrixXd::Zero(9, 9), std::vector<int>(9, -1)};
  for (int k = 0; k < 9; ++k) {
    if (rows[k].output) {
      const int y = index_of(m.outputs, rows[k].output);
      if (y < 0) throw InvalidInput(std::string("body8: output ") + rows[k].output + " missing");
      // (without inputs no output depends on them: the maximum of an empty row read through a
      // null pointer and crashed, linearize --reduce body8 --inputs controls without controls)
      if (m.D.cols() > 0 && m.D.row(y).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + m.C.row(y).cwiseAbs().maxCoeff()))
        throw InvalidInput(std::string("body8: output ") + rows[k].output + " depends on the inputs");
      b.T.row(k) = m.C.row(y);
      b.output_row[k] = y;
    } else {
      b.T(k, index_of(m.states, rows[k].state)) = 1.0;
    }
  }
  return b;
}

// body8's scaling of (u, w, q, theta, v, p, phi, r): angles and rates to degrees.
constexpr double kBody8Scale[8] = {1.0, 1.0, kDegPerRad, kDegPerRad, 1.0, kDegPerRad, kDegPerRad, kDegPerRad};

}  // namespace

StateSpace quasi_static(const StateSpace& m, std::vector<StateSpaceTangent>* tangents) {
  std::vector<int> f, r;
  split_states(m, f, r);
  std::vector<int> all_u(m.inputs.size()), all_y(m.outputs.size());
  for (size_t i = 0; i < all_u.size(); ++i) all_u[i] = static_cast<int>(i);
  for (size_t i = 0; i < all_y.size(); ++i) all_y[i] = static_cast<int>(i);
  const Eigen::MatrixXd Aff = pick(m.A, f, f), Afr = pick(m.A, f, r), Arf = pick(m.A, r, f), Arr = pick(m.A, r, r);
  const Eigen::MatrixXd Bf = pick(m.B, f, all_u), Br = pick(m.B, r, all_u);
  const Eigen::MatrixXd Cf = pick(m.C, all_y, f), Cr = pick(m.C, all_y, r);
  Eigen::FullPivLU<Eigen::MatrixXd> lu;  // (not of an empty matrix: its norm is undefined in Eigen)
  if (!r.empty()) lu.compute(Arr);
  if (!r.empty() && lu.rank() < static_cast<int>(r.size()))
    throw OperationFailed("quasi-static reduction: the rotor and inflow block A_rr is singular");
  StateSpace out;
  out.frame = m.frame;
  out.azimuth = m.azimuth;
  for (int i : f) out.states.push_back(m.states[i]);
  out.inputs = m.inputs;
  out.outputs = m.outputs;
  if (r.empty()) {
    out.A = Aff, out.B = Bf, out.C = Cf, out.D = m.D;
    if (tangents)
      for (StateSpaceTangent& t : *tangents) t = {pick(t.A, f, f), pick(t.B, f, all_u), pick(t.C, all_y, f), t.D};
    return out;
  }
  // (an empty right-hand side, no inputs or no kept states, is built directly: Eigen's solve on
  // an empty block binds a reference to a null pointer, undefined behaviour)
  const auto solve = [&lu](const Eigen::MatrixXd& rhs) -> Eigen::MatrixXd {
    if (rhs.cols() == 0) return Eigen::MatrixXd::Zero(rhs.rows(), 0);
    return lu.solve(rhs);
  };
  const Eigen::MatrixXd X_f = solve(Arf), X_u = solve(Br);  // A_rr^-1 A_rf, A_rr^-1 B_r
  out.A = Aff - Afr * X_f;                                  // eq. 235
  out.B = Bf - Afr * X_u;                                   // eq. 236
  out.C = Cf - Cr * X_f;                                    // eq. 237
  out.D = m.D - Cr * X_u;                                   // eq. 238
  if (tangents) {
    for (StateSpaceTangent& t : *tangents) {
      const Eigen::MatrixXd dAff = pick(t.A, f, f), dAfr = pick(t.A, f, r), dArf = pick(t.A, r, f),
                            dArr = pick(t.A, r, r);
      const Eigen::MatrixXd dBf = pick(t.B, f, all_u), dBr = pick(t.B, r, all_u);
      const Eigen::MatrixXd dCf = pick(t.C, all_y, f), dCr = pick(t.C, all_y, r);
      const Eigen::MatrixXd dX_f = solve(dArf - dArr * X_f), dX_u = solve(dBr - dArr * X_u);
      t = {dAff - dAfr * X_f - Afr * dX_f, dBf - dAfr * X_u - Afr * dX_u, dCf - dCr * X_f - Cr * dX_f,
           t.D - dCr * X_u - Cr * dX_u};
    }
  }
  return out;
}

StateSpace body8(const StateSpace& m, std::vector<StateSpaceTangent>* tangents) {
  const Body8Transform transform = body8_transform(m);
  const Eigen::MatrixXd& T = transform.T;
  const std::vector<int>& output_row = transform.output_row;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(T);
  if (lu.rank() < 9) throw InvalidInput("body8: the body-axis states do not determine the fuselage states");
  const Eigen::MatrixXd T_inv = lu.inverse();
  const Eigen::MatrixXd F9 = T * m.A * T_inv, G9 = T * m.B;
  // drop the heading (eq. 240); scale angles and rates to degrees
  const double* scale = kBody8Scale;
  StateSpace out;
  out.frame = "body";
  out.azimuth = m.azimuth;
  out.A.resize(8, 8);
  out.B.resize(8, m.B.cols());
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) out.A(i, j) = scale[i] * F9(i, j) / scale[j];
    if (m.B.cols() > 0) out.B.row(i) = scale[i] * G9.row(i);  // (a row of a 0-column matrix is UB)
  }
  const std::string length = m.states[index_of(m.states, "R_mx_dot")].unit;  // e.g. ft/s
  const char* names[8] = {"u", "w", "q", "theta", "v", "p", "phi", "r"};
  const std::string units[8] = {length, length, "deg/s", "deg", length, "deg/s", "deg", "deg/s"};
  for (int i = 0; i < 8; ++i) out.states.push_back({names[i], units[i], i == 3 || i == 6 ? "euler" : "body"});
  out.inputs = m.inputs;
  out.outputs = out.states;
  out.C = Eigen::MatrixXd::Identity(8, 8);
  out.D = Eigen::MatrixXd::Zero(8, m.B.cols());
  if (tangents) {
    for (StateSpaceTangent& t : *tangents) {
      // T's output rows move with C: d(T A T^-1) = dT A T^-1 + T dA T^-1 - (T A T^-1) dT T^-1
      Eigen::MatrixXd dT = Eigen::MatrixXd::Zero(9, 9);
      for (int k = 0; k < 9; ++k)
        if (output_row[k] >= 0) dT.row(k) = t.C.row(output_row[k]);
      const Eigen::MatrixXd dF9 = dT * m.A * T_inv + T * t.A * T_inv - F9 * dT * T_inv, dG9 = dT * m.B + T * t.B;
      StateSpaceTangent d{Eigen::MatrixXd(8, 8), Eigen::MatrixXd(8, m.B.cols()), Eigen::MatrixXd::Zero(8, 8),
                          Eigen::MatrixXd::Zero(8, m.B.cols())};
      for (int i = 0; i < 8; ++i) {
        for (int j = 0; j < 8; ++j) d.A(i, j) = scale[i] * dF9(i, j) / scale[j];
        if (m.B.cols() > 0) d.B.row(i) = scale[i] * dG9.row(i);
      }
      t = std::move(d);
    }
  }
  return out;
}

BilinearForms quasi_static_pullback(const StateSpace& m, const BilinearForms& reduced) {
  using cd = std::complex<double>;
  std::vector<int> f, r;
  split_states(m, f, r);
  const Eigen::Index nf = static_cast<Eigen::Index>(f.size()), n = static_cast<Eigen::Index>(m.states.size());
  const Eigen::Index nforms = reduced.size();
  const bool with_C = reduced.left_C.rows() > 0;
  if (reduced.left_A.cols() != nf || reduced.right.rows() != nf || reduced.left_A.rows() != nforms ||
      (with_C && (reduced.left_C.rows() != nforms || reduced.left_C.cols() != m.C.rows())))
    throw std::invalid_argument("quasi_static_pullback: the forms do not fit the reduced model");
  BilinearForms out{Eigen::MatrixXcd::Zero(nforms, n), reduced.left_C, Eigen::MatrixXcd::Zero(n, nforms)};
  for (Eigen::Index i = 0; i < nf; ++i) {
    out.left_A.col(f[static_cast<size_t>(i)]) = reduced.left_A.col(i);
    out.right.row(f[static_cast<size_t>(i)]) = reduced.right.row(i);
  }
  if (r.empty() || nforms == 0) return out;
  const Eigen::MatrixXd Arr = pick(m.A, r, r);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(Arr), lu_t(Arr.transpose());
  if (lu.rank() < static_cast<Eigen::Index>(r.size()))
    throw OperationFailed("quasi-static reduction: the rotor and inflow block A_rr is singular");
  std::vector<int> all_y(m.outputs.size());
  for (size_t i = 0; i < all_y.size(); ++i) all_y[i] = static_cast<int>(i);
  // R_r = -A_rr^-1 A_rf r;  L_r = -(l_A A_fr + l_C C_r) A_rr^-1, i.e. L_r^T = -A_rr^-T (...)^T
  const Eigen::MatrixXcd R_r = -solve_complex(lu, pick(m.A, r, f).cast<cd>() * reduced.right);
  Eigen::MatrixXcd rhs = pick(m.A, f, r).transpose().cast<cd>() * reduced.left_A.transpose();
  if (with_C) rhs += pick(m.C, all_y, r).transpose().cast<cd>() * reduced.left_C.transpose();
  const Eigen::MatrixXcd L_r = -solve_complex(lu_t, rhs).transpose();
  for (size_t i = 0; i < r.size(); ++i) {
    out.left_A.col(r[i]) = L_r.col(static_cast<Eigen::Index>(i));
    out.right.row(r[i]) = R_r.row(static_cast<Eigen::Index>(i));
  }
  return out;
}

BilinearForms body8_pullback(const StateSpace& m, const BilinearForms& body8_forms) {
  using cd = std::complex<double>;
  const Eigen::Index nforms = body8_forms.size();
  if (body8_forms.left_A.cols() != 8 || body8_forms.right.rows() != 8 || body8_forms.left_A.rows() != nforms)
    throw std::invalid_argument("body8_pullback: the forms do not fit body8's states");
  const Body8Transform b = body8_transform(m);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(b.T);
  if (lu.rank() < 9) throw InvalidInput("body8: the body-axis states do not determine the fuselage states");
  const Eigen::MatrixXcd T = b.T.cast<cd>();
  const Eigen::MatrixXcd F9 = (b.T * m.A * lu.inverse()).cast<cd>();
  const Eigen::Index ny = m.C.rows();
  BilinearForms out{Eigen::MatrixXcd::Zero(2 * nforms, 9), Eigen::MatrixXcd::Zero(2 * nforms, ny),
                    Eigen::MatrixXcd::Zero(9, 2 * nforms)};
  for (Eigen::Index i = 0; i < nforms; ++i) {
    Eigen::RowVectorXcd l = Eigen::RowVectorXcd::Zero(9);
    Eigen::VectorXcd rho = Eigen::VectorXcd::Zero(9);
    for (int j = 0; j < 8; ++j)
      l(j) = body8_forms.left_A(i, j) * kBody8Scale[j], rho(j) = body8_forms.right(j, i) / kBody8Scale[j];
    const Eigen::VectorXcd R1 = solve_complex(lu, rho);  // T^-1 rho
    const Eigen::RowVectorXcd lF9 = l * F9;
    out.left_A.row(2 * i) = l * T;
    out.right.col(2 * i) = R1;
    out.right.col(2 * i + 1) = m.A.cast<cd>() * R1;
    for (int k = 0; k < 9; ++k) {
      const int y = b.output_row[static_cast<size_t>(k)];
      if (y < 0) continue;
      out.left_C(2 * i, y) -= lF9(k);
      out.left_C(2 * i + 1, y) += l(k);
    }
  }
  return out;
}

StateSpace with_pilot_inputs(const StateSpace& m, const MixerParameters& mixer,
                             std::vector<StateSpaceTangent>* tangents) {
  if (mixer.empty()) throw InvalidInput("the case has no mixer: pilot inputs are not defined");
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(m.inputs.size(), mixer.inputs.size());  // d(controls)/d(inches)
  for (size_t k = 0; k < mixer.controls.size(); ++k) {
    const int i = index_of(m.inputs, mixer.controls[k]);
    if (i < 0)
      throw InvalidInput("pilot inputs: the mixer drives " + mixer.controls[k] +
                         ", which is not an input of the linear model");
    S.row(i) = mixer.gain.row(k);
  }
  StateSpace out = m;
  out.B = m.B * S;
  out.D = m.D * S;
  if (tangents)
    for (StateSpaceTangent& t : *tangents) t.B = t.B * S, t.D = t.D * S;  // S is constant
  out.inputs.clear();
  for (size_t k = 0; k < mixer.inputs.size(); ++k) out.inputs.push_back({mixer.inputs[k], "in", "pilot"});
  return out;
}

}  // namespace rotorad::linear
