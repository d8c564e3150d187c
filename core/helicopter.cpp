// Assembly of the fuselage, main rotor, blade aerodynamics, inflow, empennage, tail rotor and
// main-rotor downwash (seed eq. 1-165) into E and Y. Every vector is resolved in the body
// frame F unless its name says otherwise
// (p_AB_F: position from A to B in F; v_A_F, a_A_F: inertial velocity and acceleration of
// point A in F; w_X_F, dw_X_F: angular velocity and acceleration of frame X relative to the
// inertial frame I, in F; C_FX: columns are X's unit vectors in F).
#include "core/helicopter.h"

#include "core/multiblade.h"
#include "core/pitt_peters.h"
#include "core/units.h"
#include "core/rotation.h"
#include "core/tail_rotor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace rotorad {

namespace {

using units::kPi;

template <typename T>
using BladeVector = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, kRotorDofTypes * kMaxBlades, 1>;
template <typename T>
using OutputVector = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, (kMaxBladeAccelerometers + 3) * kMaxBlades, 1>;
template <typename T>
using GroupVector = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, kMaxBlades, 1>;

// Velocity and acceleration of a point fixed in a moving body.
template <typename T>
struct PointMotion {
  Vec3<T> v;
  Vec3<T> a;
};

template <typename T>
PointMotion<T> body_point(const PointMotion<T>& origin, const Vec3<T>& w, const Vec3<T>& dw, const Vec3<T>& p) {
  const Vec3<T> wxp = cross3(w, p);
  return {origin.v + wxp, origin.a + cross3(dw, p) + cross3(w, wxp)};
}

// d'Alembert inertial moment about a body's c.g.: -(I dw + w x I w), inertia resolved in F.
template <typename T>
Vec3<T> inertial_moment(const Mat3<T>& I_F, const Vec3<T>& w, const Vec3<T>& dw) {
  return -(I_F * dw + cross3(w, I_F * w));
}

template <typename T>
Mat3<T> cast3(const Mat3d& m) {
  return m.template cast<T>();
}
template <typename T>
Vec3<T> cast3(const Vec3d& v) {
  return v.template cast<T>();
}

// Induced velocity of the inflow model at a point, and the disk frame A.
template <typename T>
struct InflowField {
  InflowModel model = InflowModel::kNone;
  Mat3<T> C_FA;  // disk frame: H tilted by the cyclic flapping (figure 12), z_A down
  T lambda0, lambda1s, lambda1c;
  double omega_r = 0, radius = 0;

  // eq. 118: lambda = lambda_0 + lambda_1s r sin psi + lambda_1c r cos psi, along z_A (down);
  // with psi from aft, counter-clockwise from above, r cos psi = -x_A and r sin psi = y_A.
  Vec3<T> induced_velocity_F(const Vec3<T>& p_hx_F) const {
    if (model == InflowModel::kNone) return Vec3<T>::Zero();
    if (model == InflowModel::kUniform) return (omega_r * lambda0) * C_FA.col(2);
    const Vec3<T> p_A = C_FA.transpose() * p_hx_F;
    const T lam = lambda0 + lambda1s * (p_A(1) / radius) - lambda1c * (p_A(0) / radius);
    return (omega_r * lam) * C_FA.col(2);
  }
};

// Bilinear lookup z(x, y) in a row-major table (rows x, columns y), both abscissae held at the ends.
template <typename T>
T bilinear_table(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& z, T x, T y) {
  auto interval = [](const std::vector<double>& v, T& a) {
    if (value_of(a) <= v.front()) a = T(v.front()) + 0.0 * a;
    if (value_of(a) >= v.back()) a = T(v.back()) + 0.0 * a;
    const auto it = std::upper_bound(v.begin(), v.end(), value_of(a));
    return std::clamp(static_cast<int>(it - v.begin()) - 1, 0, static_cast<int>(v.size()) - 2);
  };
  const int i = interval(xs, x), j = interval(ys, y);
  const int ny = static_cast<int>(ys.size());
  const T u = (x - xs[i]) / (xs[i + 1] - xs[i]);
  const T w = (y - ys[j]) / (ys[j + 1] - ys[j]);
  auto at = [&](int a, int b) { return z[static_cast<size_t>(a * ny + b)]; };
  return T((1.0 - u) * ((1.0 - w) * at(i, j) + w * at(i, j + 1)) +
           u * ((1.0 - w) * at(i + 1, j) + w * at(i + 1, j + 1)));
}

// Piecewise-linear lookup y(x), held at the ends.
template <typename T>
T linear_table(const std::vector<double>& xs, const std::vector<double>& ys, T x) {
  if (value_of(x) <= xs.front()) return T(ys.front()) + 0.0 * x;
  if (value_of(x) >= xs.back()) return T(ys.back()) + 0.0 * x;
  const auto it = std::upper_bound(xs.begin(), xs.end(), value_of(x));
  const size_t i = static_cast<size_t>(it - xs.begin()) - 1;
  const T u = (x - xs[i]) / (xs[i + 1] - xs[i]);
  return T((1.0 - u) * ys[i] + u * ys[i + 1]);
}

// Euler-angle rate matrix S (eq. 171): w_F/I in F = S(theta) theta', and its time derivative.
template <typename T>
void euler_rate_matrix(const Vec3<T>& th, const Vec3<T>& thd, Mat3<T>& S, Mat3<T>& Sdot) {
  using std::cos;
  using std::sin;
  const T cx = cos(th(0)), sx = sin(th(0)), cy = cos(th(1)), sy = sin(th(1));
  const T zero(0.0), one(1.0);
  S << one, zero, T(-sy), zero, cx, T(sx * cy), zero, T(-sx), T(cx * cy);
  const T xd = thd(0), yd = thd(1);
  Sdot << zero, zero, T(-cy * yd), zero, T(-sx * xd), T(cx * cy * xd - sx * sy * yd), zero, T(-cx * xd),
      T(-sx * cy * xd - cx * sy * yd);
}

}  // namespace

template <typename T>
void evaluate(const Model& model, const Representation& rep, const VectorX<T>& X, VectorX<T>& E, VectorX<T>& Y,
              RotorSummary<T>* summary) {
  using std::cos;
  using std::sin;
  const Layout& L = model.layout();
  const HelicopterParameters& P = model.parameters();
  const RotorParameters& rotor = P.rotor;
  const int nb = L.nb;
  if (X.size() != L.size_x() || E.size() != L.size_e() || Y.size() != L.size_y())
    throw std::invalid_argument("evaluate: X, E or Y has the wrong size for this model");

  // ---- Fixed DOF and fuselage kinematics (eq. 14-27, 169-171) -------------------------------
  const Vec3<T> theta = X.template segment<3>(L.f());
  const Vec3<T> theta_dot = X.template segment<3>(L.fd());
  const Vec3<T> theta_ddot = X.template segment<3>(L.fdd());
  const Vec3<T> R_dot_I = X.template segment<3>(L.fd() + 3);
  const Vec3<T> R_ddot_I = X.template segment<3>(L.fdd() + 3);
  const T psi = X(L.f() + kPsi), psi_dot = X(L.fd() + kPsi), psi_ddot = X(L.fdd() + kPsi);

  const Mat3<T> C_IF =
      rotation_about(Axis::kZ, theta(2)) * rotation_about(Axis::kY, theta(1)) * rotation_about(Axis::kX, theta(0));
  const Mat3<T> C_FI = C_IF.transpose();
  Mat3<T> S, S_dot;
  euler_rate_matrix(theta, theta_dot, S, S_dot);
  const Vec3<T> w_F = S * theta_dot;
  const Vec3<T> dw_F = S * theta_ddot + S_dot * theta_dot;
  const PointMotion<T> m_motion{C_FI * R_dot_I, C_FI * R_ddot_I};
  const Vec3<T> g_F = C_FI * Vec3<T>(T(0.0), T(0.0), T(P.environment.gravity));
  const int iu = L.u();
  const Vec3<T> V_G_F = C_FI * Vec3<T>(X(iu + kGustX), X(iu + kGustY), X(iu + kGustZ));
  // The air density: rho its value, `density` as the sensitivities may seed it (Model::seeded_value:
  // T in the seed-carrying scalars); the model's own data below are read the same way.
  const double rho = P.environment.air_density;
  const auto density = model.seeded_value<T>(ModelSeed::kAirDensity);

  // ---- Rotor DOF and blade controls in rotating coordinates (eq. 194-196) -------------------
  BladeVector<T> r(L.nr), rd(L.nr), rdd(L.nr);
  BladeVector<T> th(L.ntheta), thd(L.ntheta), thdd(L.ntheta);
  if (rep.rotor_nonrotating) {
    GroupVector<T> xN(nb), xNd(nb), xNdd(nb), xR(nb), xRd(nb), xRdd(nb);
    for (int j = 0; j < kRotorDofTypes; ++j) {
      xN = X.segment(L.r() + j * nb, nb);
      xNd = X.segment(L.rd() + j * nb, nb);
      xNdd = X.segment(L.rdd() + j * nb, nb);
      multiblade::to_rotating(nb, psi, psi_dot, psi_ddot, xN, xNd, xNdd, xR, xRd, xRdd);
      r.segment(j * nb, nb) = xR;
      rd.segment(j * nb, nb) = xRd;
      rdd.segment(j * nb, nb) = xRdd;
    }
  } else {
    r = X.segment(L.r(), L.nr);
    rd = X.segment(L.rd(), L.nr);
    rdd = X.segment(L.rdd(), L.nr);
  }
  if (rep.controls_nonrotating) {
    // Nonrotating controls are held constant; the rotating blade pitch then has the rates of
    // the transform alone (psi' dT/dpsi theta_N, ...).
    GroupVector<T> xN(nb), zero(nb), xR(nb), xRd(nb), xRdd(nb);
    for (int k = 0; k < nb; ++k) zero(k) = T(0.0);
    for (int j = 0; j < kBladeControlTypes; ++j) {
      xN = X.segment(L.theta() + j * nb, nb);
      multiblade::to_rotating(nb, psi, psi_dot, psi_ddot, xN, zero, zero, xR, xRd, xRdd);
      th.segment(j * nb, nb) = xR;
      thd.segment(j * nb, nb) = xRd;
      thdd.segment(j * nb, nb) = xRdd;
    }
  } else {
    th = X.segment(L.theta(), L.ntheta);
    for (int i = 0; i < L.ntheta; ++i) thd(i) = thdd(i) = T(0.0);
  }

  // ---- Hub and rotor frame (eq. 14-18, 63, 67) ----------------------------------------------
  const Mat3<T> C_FH = cast3<T>(model.C_FH());
  const Vec3<T> z_R_F = -C_FH.col(2);  // rotor frames have z up: rotation is +psi' z_R
  const Vec3<T> p_mh_F = cast3<T>(model.p_mh_F());
  const PointMotion<T> h_motion = body_point(m_motion, w_F, dw_F, p_mh_F);
  const Vec3<T> w_R = w_F + psi_dot * z_R_F;
  const Vec3<T> dw_R = dw_F + psi_ddot * z_R_F + cross3(w_F, psi_dot * z_R_F);

  // ---- Inflow field: disk frame A from the cyclic flapping (figure 12, eq. 118) --------------
  InflowField<T> inflow;
  inflow.model = rotor.inflow.model;
  inflow.omega_r = rotor.omega * rotor.radius;
  inflow.radius = rotor.radius;
  T flap_1c(0.0), flap_1s(0.0);
  for (int k = 0; k < nb; ++k) {
    const T psi_k = psi + multiblade::blade_azimuth_offset(nb, k);
    flap_1c += (2.0 / nb) * r(L.blade_index(kFlap, k)) * cos(psi_k);
    flap_1s += (2.0 / nb) * r(L.blade_index(kFlap, k)) * sin(psi_k);
  }
  // tipped forward by the cosine flapping and to the left by the sine flapping
  inflow.C_FA = C_FH * rotation_about(Axis::kY, T(-flap_1c)) * rotation_about(Axis::kX, T(-flap_1s));
  if (rotor.inflow.model == InflowModel::kPittPeters) {
    inflow.lambda0 = X(L.x());
    inflow.lambda1s = X(L.x() + 1);
    inflow.lambda1c = X(L.x() + 2);
  } else {
    inflow.lambda0 = T(rotor.inflow.model == InflowModel::kUniform ? rotor.inflow.uniform_value : 0.0);
    inflow.lambda1s = inflow.lambda1c = T(0.0);
  }

  // ---- Blades (eq. 48-112) ------------------------------------------------------------------
  const auto& chain = model.hinge_chain();
  const auto& nodes = model.span_nodes();
  const auto& weights = model.span_weights();
  const Mat3<T> I_B = cast3<T>(rotor.blade_inertia);
  const Vec3<T> p_fb_B(T(model.seeded_value<T>(ModelSeed::kBladeCgX)), T(model.seeded_value<T>(ModelSeed::kBladeCgY)),
                       T(model.seeded_value<T>(ModelSeed::kBladeCgZ)));
  const auto blade_mass = model.seeded_value<T>(ModelSeed::kBladeMass);
  const auto first_offset = model.seeded_value<T>(ModelSeed::kFirstOffset);
  const auto twist_root = model.seeded_value<T>(ModelSeed::kTwistRoot);
  const auto twist_slope = model.seeded_value<T>(ModelSeed::kTwistSlope);
  const SpringModel& springs = model.spring_model();
  const SectionAeroModel& section_model = model.section_aero_model();

  Vec3<T> Q_H = Vec3<T>::Zero();  // rotor force on the fuselage at h
  Vec3<T> M_H = Vec3<T>::Zero();  // rotor moment about h
  Vec3<T> F_aero_rotor = Vec3<T>::Zero();
  Vec3<T> M_aero_rotor = Vec3<T>::Zero();  // about h
  // for the load budget only (summary): weight of blades and hub about h, and the part of M_H
  // that the first offset e makes, sum of p_he x F_T (the hinges' own moments are the rest)
  const bool want_loads = summary != nullptr;
  Vec3<T> F_gravity_rotor = Vec3<T>::Zero(), M_gravity_rotor = Vec3<T>::Zero(), M_offset = Vec3<T>::Zero();
  OutputVector<T> blade_out(L.nw);
  BladeVector<T> r_eq(L.nr);
  const int n_acc = L.n_blade_accelerometers;

  for (int k = 0; k < nb; ++k) {
    const T psi_k = psi + multiblade::blade_azimuth_offset(nb, k);
    const T c = cos(psi_k), s = sin(psi_k);
    // R frame of blade k (figure 5): x_R out along the blade, z_R up, psi_k from aft and
    // counter-clockwise from above: in H, x_R = (-cos, sin, 0), y_R = (sin, cos, 0), z_R = -z_H.
    Mat3<T> C_HR;
    C_HR << -c, s, T(0.0), s, c, T(0.0), T(0.0), T(0.0), T(-1.0);
    const Mat3<T> C_FR = C_FH * C_HR;
    const Vec3<T> p_he_F = first_offset * C_FR.col(0);
    const PointMotion<T> e_motion = body_point(h_motion, w_R, dw_R, p_he_F);

    // Walk the hinge chain (Table 1): orientation, angular velocity and acceleration.
    const T angle_flap = r(L.blade_index(kFlap, k)), rate_flap = rd(L.blade_index(kFlap, k)),
            acc_flap = rdd(L.blade_index(kFlap, k));
    const T angle_lag = r(L.blade_index(kLag, k)), rate_lag = rd(L.blade_index(kLag, k)),
            acc_lag = rdd(L.blade_index(kLag, k));
    const T angle_tor = r(L.blade_index(kTorsion, k)), rate_tor = rd(L.blade_index(kTorsion, k)),
            acc_tor = rdd(L.blade_index(kTorsion, k));
    const T pitch = th(L.blade_index(kPitch, k)), pitch_d = thd(L.blade_index(kPitch, k)),
            pitch_dd = thdd(L.blade_index(kPitch, k));

    Mat3<T> C = C_FR;
    Vec3<T> w = w_R, dw = dw_R;  // of the frame reached so far along the chain
    Mat3<T> C_FL = C_FR, C_FS = C_FR;
    Vec3<T> w_L = w_R, dw_L = dw_R;
    Mat3<T> axes;  // columns: flap, lag, torsion axes in F
    std::array<bool, 3> axis_at_f{false, false, true};
    for (const ChainRotation& rot : chain) {
      T q(0.0), qd(0.0), qdd(0.0);
      int dof = -1;
      switch (rot.source) {
        case ChainRotation::Source::kConstant: q = T(rot.constant_angle), qd = T(0.0), qdd = T(0.0); break;
        case ChainRotation::Source::kFlap: q = angle_flap, qd = rate_flap, qdd = acc_flap, dof = kFlap; break;
        case ChainRotation::Source::kLag: q = angle_lag, qd = rate_lag, qdd = acc_lag, dof = kLag; break;
        case ChainRotation::Source::kTorsion: q = angle_tor, qd = rate_tor, qdd = acc_tor, dof = kTorsion; break;
        case ChainRotation::Source::kPitchControl: q = pitch, qd = pitch_d, qdd = pitch_dd; break;
      }
      const Vec3<T> a_F = C * cast3<T>(axis_vector(rot.axis));
      if (dof >= 0) {
        axes.col(dof) = a_F;
        axis_at_f[dof] = rot.at_second_hinge;
      }
      C = C * rotation_about(rot.axis, q);
      dw = dw + qdd * a_F + cross3(w, qd * a_F);
      w = w + qd * a_F;
      if (rot.ends_spring_frame) C_FS = C;
      if (rot.ends_first_hinge) {
        C_FL = C;
        w_L = w;
        dw_L = dw;
      }
    }
    const Mat3<T>& C_FB = C;
    const Vec3<T>& w_B = w;
    const Vec3<T>& dw_B = dw;

    // Second hinge f on the massless link (eq. 72, 76).
    const Vec3<T> p_ef_F = rotor.second_offset * C_FL.col(0);
    const PointMotion<T> f_motion = body_point(e_motion, w_L, dw_L, p_ef_F);
    const Vec3<T> p_hf_F = p_he_F + p_ef_F;

    // Inertia and gravity of the blade (eq. 74, 77, 82-83), moment about f.
    const Vec3<T> p_fb_F = C_FB * p_fb_B;
    const PointMotion<T> b_motion = body_point(f_motion, w_B, dw_B, p_fb_F);
    const Mat3<T> I_B_F = C_FB * I_B * C_FB.transpose();
    const Vec3<T> F_IG = blade_mass * (g_F - b_motion.a);
    const Vec3<T> M_IG = inertial_moment(I_B_F, w_B, dw_B) + cross3(p_fb_F, F_IG);

    // Blade-section aerodynamics integrated from x1 to x2 (eq. 92-104).
    Vec3<T> F_A = Vec3<T>::Zero(), M_A = Vec3<T>::Zero();
    for (size_t i = 0; i < nodes.size(); ++i) {
      const double x = nodes[i];
      const Vec3<T> p_fx_F = x * C_FB.col(0);
      const PointMotion<T> x_motion = body_point(f_motion, w_B, dw_B, p_fx_F);
      const T twist(twist_slope * x + twist_root);
      const Mat3<T> C_FC = C_FB * rotation_about(Axis::kX, twist);
      const Vec3<T> V_c = V_G_F + inflow.induced_velocity_F(p_hf_F + p_fx_F) - x_motion.v;  // eq. 97
      const Vec3<T> A_c = -x_motion.a;                                                      // eq. 98
      SectionFlow<T> flow;
      flow.u_tangential = -V_c.dot(C_FC.col(1));
      flow.u_normal = V_c.dot(C_FC.col(2));
      flow.u_radial = V_c.dot(C_FC.col(0));
      flow.w_dot = A_c.dot(C_FC.col(2)) + V_c.dot(cross3(w_B, C_FC.col(2)));
      flow.pitch_rate = w_B.dot(C_FC.col(0));
      flow.pitch_accel = dw_B.dot(C_FC.col(0));
      flow.span = x;
      const SectionLoads<T> loads = section_model.calc(flow);
      const Vec3<T> f_F = loads.force_y * C_FC.col(1) + loads.force_z * C_FC.col(2);
      F_A += weights[i] * f_F;
      M_A += weights[i] * (cross3(p_fx_F, f_F) + loads.moment_x * C_FC.col(0));
    }

    const Vec3<T> F_T = F_IG + F_A;  // eq. 48-49: the blade's total load, moment about f
    const Vec3<T> M_T = M_IG + M_A;

    // Generalized forces of flap, lag and torsion (eq. 55-60): moment of the outboard loads
    // about each hinge axis through its hinge point.
    Vec3<T> Q_blade;
    for (int j = 0; j < kRotorDofTypes; ++j) {
      const Vec3<T> moment = axis_at_f[j] ? M_T : Vec3<T>(M_T + cross3(p_ef_F, F_T));
      Q_blade(j) = axes.col(j).dot(moment);
    }
    // hinge moments as outputs (eq. 107-112): outboard loads only, springs excluded
    blade_out(nb * n_acc + 0 * nb + k) = Q_blade(kFlap);
    blade_out(nb * n_acc + 1 * nb + k) = Q_blade(kLag);
    blade_out(nb * n_acc + 2 * nb + k) = Q_blade(kTorsion);

    HingeState<T> hinge;
    hinge.blade = k;
    hinge.azimuth = psi_k;
    hinge.angle = Vec3<T>(angle_flap, angle_lag, angle_tor);
    hinge.rate = Vec3<T>(rate_flap, rate_lag, rate_tor);
    hinge.axes_F = axes;
    hinge.C_FS = C_FS;
    Q_blade += springs.calc(hinge);
    Q_blade(kFlap) += th(L.blade_index(kFlapMoment, k));
    Q_blade(kLag) += th(L.blade_index(kLagMoment, k));
    for (int j = 0; j < kRotorDofTypes; ++j) r_eq(L.blade_index(j, k)) = Q_blade(j);

    // Blade accelerometers (eq. 105-106): specific force along the measured direction.
    for (int n = 0; n < n_acc; ++n) {
      const auto& acc = rotor.blade_accelerometers[n];
      const PointMotion<T> pm = body_point(f_motion, w_B, dw_B, Vec3<T>(C_FB * cast3<T>(acc.position)));
      blade_out(k + nb * n) = (pm.a - g_F).dot(C_FB * cast3<T>(acc.direction));
    }

    // Loads transferred to the hub (eq. 52-53, 61-62).
    Q_H += F_T;
    M_H += M_T + cross3(p_hf_F, F_T);
    F_aero_rotor += F_A;
    M_aero_rotor += M_A + cross3(p_hf_F, F_A);
    if (want_loads) {
      const Vec3<T> W_B = blade_mass * g_F;
      F_gravity_rotor += W_B;
      M_gravity_rotor += cross3(Vec3<T>(p_hf_F + p_fb_F), W_B);
      M_offset += cross3(p_he_F, F_T);
    }
  }

  // Hub mass (eq. 80-81); its orientation is that of blade 1's rotor frame.
  if (rotor.hub_mass > 0.0 || !rotor.hub_inertia.isZero()) {
    const T c = cos(psi), s = sin(psi);
    Mat3<T> C_HR1;
    C_HR1 << -c, s, T(0.0), s, c, T(0.0), T(0.0), T(0.0), T(-1.0);
    const Mat3<T> C_FR1 = C_FH * C_HR1;
    const Mat3<T> I_R_F = C_FR1 * cast3<T>(rotor.hub_inertia) * C_FR1.transpose();
    Q_H += rotor.hub_mass * (g_F - h_motion.a);
    M_H += inertial_moment(I_R_F, w_R, dw_R);
    if (want_loads) F_gravity_rotor += rotor.hub_mass * g_F;
  }

  // ---- Inflow equations, Pitt/Peters in the disk frame (eq. 113-135) ------------------------
  const double omega_r = rotor.omega * rotor.radius;
  const Mat3<T>& C_FA = inflow.C_FA;
  const Vec3<T> V_h_A = C_FA.transpose() * Vec3<T>(V_G_F - h_motion.v);  // eq. 113
  const T mu_x = -V_h_A(0) / omega_r;  // mu cos(delta): delta = azimuth of the in-plane wind
  const T mu_y = V_h_A(1) / omega_r;   // mu sin(delta)
  const T mu2 = mu_x * mu_x + mu_y * mu_y;
  const T lambda_fs = V_h_A(2) / omega_r;       // eq. 116, positive down through the disk
  const T lambda = lambda_fs + inflow.lambda0;  // eq. 117
  const SeedableValue<T> norm_force = density * kPi * rotor.radius * rotor.radius * omega_r * omega_r;
  const bool has_air = value_of(norm_force) > 0;
  const Vec3<T> F_aero_A = C_FA.transpose() * F_aero_rotor;
  const Vec3<T> M_aero_A = C_FA.transpose() * M_aero_rotor;
  const T C_T = has_air ? T(-F_aero_A(2) / norm_force) : T(0.0);
  const T C_s = has_air ? T(-M_aero_A(0) / (norm_force * rotor.radius)) : T(0.0);
  const T C_c = has_air ? T(-M_aero_A(1) / (norm_force * rotor.radius)) : T(0.0);
  if (rotor.inflow.model == InflowModel::kPittPeters) {
    const Mat3<T> L_A = pitt_peters_L_disk(mu_x, mu_y, lambda, inflow.lambda0);
    const Vec3<T> lam(X(L.x()), X(L.x() + 1), X(L.x() + 2));
    const Vec3<T> lam_dot(X(L.xd()), X(L.xd() + 1), X(L.xd() + 2));
    const Vec3<T> C_load(C_T, C_s, C_c);
    const double m_cyc = kPittPetersCyclicMass;
    const Vec3<T> M_lam_dot(model.inflow_m0() * lam_dot(0), m_cyc * lam_dot(1), m_cyc * lam_dot(2));
    // eq. 119 in nondimensional time (d/dtau = d/dt / Omega)
    const Vec3<T> x_eq = C_load - L_A.inverse() * lam - M_lam_dot / rotor.omega;
    E.template segment<3>(L.x_eq()) = x_eq;
  }

  // ---- Fuselage (eq. 1-13, 28-39) -----------------------------------------------------------
  Vec3<T> p_mc_F;
  if constexpr (carries_seeds_v<T>)
    p_mc_F = model.seeded_p_mc_F<T>();
  else
    p_mc_F = cast3<T>(model.p_mc_F());
  const PointMotion<T> c_motion = body_point(m_motion, w_F, dw_F, p_mc_F);
  // (the mass and the principal moments as the sensitivities may seed them: Model::seeded_value)
  Mat3<T> I_F = cast3<T>(model.fuselage_inertia_F());
  I_F(0, 0) = model.seeded_value<T>(ModelSeed::kFuselageIxx);
  I_F(1, 1) = model.seeded_value<T>(ModelSeed::kFuselageIyy);
  I_F(2, 2) = model.seeded_value<T>(ModelSeed::kFuselageIzz);
  I_F(0, 1) = I_F(1, 0) = -model.seeded_value<T>(ModelSeed::kFuselageIxy);  // (the tensor holds -ixy)
  I_F(0, 2) = I_F(2, 0) = -model.seeded_value<T>(ModelSeed::kFuselageIxz);
  I_F(1, 2) = I_F(2, 1) = -model.seeded_value<T>(ModelSeed::kFuselageIyz);
  const auto fuselage_mass = model.seeded_value<T>(ModelSeed::kFuselageMass);
  const Vec3<T> Q_IG = fuselage_mass * (g_F - c_motion.a);
  const Vec3<T> L_IG = inertial_moment(I_F, w_F, dw_F) + cross3(p_mc_F, Q_IG);

  const Vec3<T> p_ma_F = cast3<T>(model.p_ma_F());
  const PointMotion<T> a_motion = body_point(m_motion, w_F, dw_F, p_ma_F);
  // optional main-rotor wash at the fuselage (GenHel tables 2.5.1-2.5.2, core/parameters.h)
  Vec3<T> V_wash_F = Vec3<T>::Zero();
  if (P.fuselage.rotor_wash.enabled && rotor.inflow.model != InflowModel::kNone) {
    const RotorWashOnFuselage& w = P.fuselage.rotor_wash;
    const T chi = atan2_t(T(safe_sqrt(mu2)), lambda) * units::kDegPerRad;
    const T a1 = -flap_1c * units::kDegPerRad;  // + disk tilted aft
    const T ekx = bilinear_table(w.a1_deg, w.chi_deg, w.ekx, a1, chi);
    const T ekz = bilinear_table(w.a1_deg, w.chi_deg, w.ekz, a1, chi);
    const T v0 = omega_r * inflow.lambda0;
    V_wash_F = Vec3<T>(T(-ekx * v0), T(0.0 * v0), T(ekz * v0));  // air velocity: aft and down
  }
  // A seeded density: the built-in fuselage models' loads are rho times those at rho = 1 (the
  // interface takes a double density; ad::can_seed refuses the density for any other model).
  const bool density_seeded = carries_seeds_v<T> && model.seed_direction(ModelSeed::kAirDensity) >= 0;
  FuselageAeroLoads<T> aero =
      model.fuselage_aero_model().calc(Vec3<T>(V_G_F + V_wash_F - a_motion.v), density_seeded ? 1.0 : rho);
  if (density_seeded) {
    aero.force_F *= density;
    aero.moment_F *= density;
  }
  const Vec3<T> L_A = aero.moment_F + cross3(p_ma_F, aero.force_F);

  const auto& fu = P.fuselage;
  Vec3<T> M_mount;
  for (int i = 0; i < 3; ++i)
    M_mount(i) = -fu.mount_stiffness(i) * (theta(i) - fu.mount_zero_angles(i)) - fu.mount_damping(i) * theta_dot(i);
  const Vec3<T> L_M = S * M_mount;  // eq. 35: about the Euler-angle axes
  const Vec3<T> Q_M = cast3<T>(fu.mount_forces);

  // Empennage surfaces (eq. 136-141), with the fuselage angles for the blockage loss.
  T alpha_f(0.0), beta_f(0.0);
  {
    const Vec3<T> u_a = a_motion.v - V_G_F;  // body velocity relative to the air at a
    const T v2 = u_a.squaredNorm();
    if (value_of(v2) > 0.0) {
      using std::asin;
      using std::sqrt;
      alpha_f = atan2_t(u_a(2), u_a(0));
      beta_f = asin(T(u_a(1) / sqrt(v2)));
    }
  }
  // Optional fuselage downwash at the tail (GenHel table 3.5.4, core/parameters.h): the air's
  // velocity relative to the fuselage at a (with the rotor wash, as the fuselage tables see it),
  // turned down about y_F by epsilon(alpha_wf), minus its unturned self, is added to the air
  // velocity at the named surfaces and the tail rotor. Only for flow from ahead (the tail
  // downstream); the table's epsilon vanishes at alpha_wf = +-90 deg, where that ends.
  Vec3<T> V_fuselage_downwash_F = Vec3<T>::Zero();
  const FuselageDownwashAtTail& fdw = P.fuselage.downwash_at_tail;
  if (fdw.enabled) {
    const Vec3<T> u = V_G_F + V_wash_F - a_motion.v;  // air relative to the fuselage at a
    if (value_of(u(0)) < 0.0) {
      using std::cos;
      using std::sin;
      const T alpha_wf = atan2_t(T(-u(2)), T(-u(0))) * units::kDegPerRad;  // atan(w / |u|) of the body's velocity
      const T eps = linear_table(fdw.alpha_deg, fdw.epsilon_deg, alpha_wf) * units::kRadPerDeg;
      const T ce = cos(eps), se = sin(eps);
      V_fuselage_downwash_F =
          Vec3<T>(T(u(0) * (ce - 1.0) + u(2) * se), T(0.0 * u(1)), T(u(2) * (ce - 1.0) - u(0) * se));
    }
  }
  // Main-rotor downwash (eq. 161-165): wake angles of the air velocity at the hub, including
  // the mean induced inflow, resolved in H; downwash = C_T f_DW(alpha_V, beta_V, |V_V|) along
  // the element's normal, faded out below the flat-wake limit.
  T wake_alpha(0.0), wake_beta(0.0), wake_speed(0.0), wake_scale(0.0);
  if (model.has_downwash()) {
    const Vec3<T> V_V_H = C_FH.transpose() * Vec3<T>(V_G_F + (omega_r * inflow.lambda0) * C_FA.col(2) - h_motion.v);
    const T v2 = V_V_H.squaredNorm();
    if (value_of(v2) > 0.0) {
      using std::sqrt;
      wake_speed = sqrt(v2);
      const T horizontal = sqrt(V_V_H(0) * V_V_H(0) + V_V_H(1) * V_V_H(1) + 1e-30);
      wake_alpha = atan2_t(V_V_H(2), horizontal);
      wake_beta = atan2_t(V_V_H(1), T(-V_V_H(0)));
      wake_scale = omega_r * C_T * flat_wake_validity(T(wake_speed / omega_r), C_T);
    }
  }
  auto downwash = [&](const DownwashTable& table) -> T {
    if (table.empty() || value_of(wake_speed) <= 0.0) return T(0.0);
    return wake_scale * table.lookup(wake_alpha, wake_beta, wake_speed);
  };

  Vec3<T> Q_S = Vec3<T>::Zero(), L_S = Vec3<T>::Zero();
  const auto& surfaces = model.tail_surfaces();
  for (size_t j = 0; j < surfaces.size(); ++j) {
    const auto& g = surfaces[j];
    const auto& sp = P.tail_surfaces[j];
    const Vec3<T> p_ms_F = cast3<T>(g.p_ms_F);
    const PointMotion<T> s_motion = body_point(m_motion, w_F, dw_F, p_ms_F);
    const Mat3<T> C_FS = cast3<T>(g.C_FS0) * rotation_about(Axis::kY, X(iu + kTailSurface0 + static_cast<int>(j)));
    const T d_TS = model.surface_downwash().empty() ? T(0.0) : downwash(model.surface_downwash()[j]);
    const Vec3<T> V_fd_F = g.fuselage_downwash ? V_fuselage_downwash_F : Vec3<T>(Vec3<T>::Zero());
    const Vec3<T> V_s_S = C_FS.transpose() * Vec3<T>(V_G_F + V_fd_F + d_TS * C_FS.col(2) - s_motion.v);  // eq. 136, 165
    const T q_ratio = tail_dynamic_pressure_ratio(sp, alpha_f, beta_f);
    const auto area = model.seeded_value<T>(Model::tail_surface_area_seed(j));
    const Vec3<T> F_s_F = C_FS * tail_surface_force_S(g.coefficients, area, density, V_s_S, q_ratio);
    Q_S += F_s_F;
    L_S += cross3(p_ms_F, F_s_F);  // eq. 7: no moment at the surface itself
    if (summary && j < static_cast<size_t>(kMaxTailSurfaces))
      summary->loads.tail_surfaces[j] = {F_s_F, cross3(p_ms_F, F_s_F)};
  }

  // Tail rotor (eq. 142-151): quasi-static flapping rotor at point r, frame T.
  Vec3<T> Q_R = Vec3<T>::Zero(), L_R = Vec3<T>::Zero();
  TailRotorResult<T> tail{};
  bool tail_converged = true;
  double tail_residual = 0.0;
  if (model.has_tail_rotor()) {
    const Vec3<T> p_mr_F = cast3<T>(model.p_mr_F());
    const Mat3<T> C_FT = cast3<T>(model.C_FT());
    const PointMotion<T> r_motion = body_point(m_motion, w_F, dw_F, p_mr_F);
    const T d_TR = downwash(model.tail_rotor_downwash());
    const Vec3<T> V_fd_F = fdw.enabled && fdw.tail_rotor ? V_fuselage_downwash_F : Vec3<T>(Vec3<T>::Zero());
    const Vec3<T> V_r_T = C_FT.transpose() * Vec3<T>(V_G_F + V_fd_F + d_TR * C_FT.col(2) - r_motion.v);  // eq. 142, 164
    tail = tail_rotor_loads(P.tail_rotor.rotor, V_r_T, X(iu + kTailRotorCollective), density);
    tail_converged = tail.converged;
    tail_residual = tail.residual;
    Q_R = C_FT * tail.force_T;
    L_R = C_FT * tail.moment_T + cross3(p_mr_F, Q_R);  // eq. 6
  }

  const Vec3<T> Q_total = Q_H + Q_IG + aero.force_F + Q_M + Q_S + Q_R;
  const Vec3<T> L_total = M_H + cross3(p_mh_F, Q_H) + L_IG + L_A + L_M + L_S + L_R;

  E.template segment<3>(L.f_eq()) = S.transpose() * L_total;  // eq. 8-10
  E.template segment<3>(L.f_eq() + 3) = C_IF * Q_total;       // eq. 11-13
  E(L.f_eq() + kPsi) = X(iu + kTorque) + M_H.dot(z_R_F);      // eq. 54

  // ---- Rotor equations and blade outputs, optionally nonrotating (eq. 191) ------------------
  if (rep.rotor_nonrotating) {
    GroupVector<T> qR(nb), qN(nb);
    for (int j = 0; j < kRotorDofTypes; ++j) {
      qR = r_eq.segment(j * nb, nb);
      multiblade::generalized_to_nonrotating(nb, psi, qR, qN);
      E.segment(L.r_eq() + j * nb, nb) = qN;
    }
  } else {
    E.segment(L.r_eq(), L.nr) = r_eq;
  }
  const int n_w_groups = n_acc + 3;
  if (rep.outputs_nonrotating) {
    GroupVector<T> wR(nb), wN(nb);
    for (int j = 0; j < n_w_groups; ++j) {
      wR = blade_out.segment(j * nb, nb);
      multiblade::to_nonrotating(nb, psi, wR, wN);
      Y.segment(L.w() + j * nb, nb) = wN;
    }
  } else {
    Y.segment(L.w(), L.nw) = blade_out;
  }

  // ---- Fuselage outputs (eq. 40-47) ---------------------------------------------------------
  const auto& p_acc = model.p_m_accel_F();
  const auto& d_acc = model.accel_direction_F();
  for (int j = 0; j < L.n_fuselage_accelerometers; ++j) {
    const PointMotion<T> pm = body_point(m_motion, w_F, dw_F, cast3<T>(p_acc[j]));
    Y(L.y() + j) = (pm.a - g_F).dot(cast3<T>(d_acc[j]));
  }
  Y.template segment<3>(L.y() + L.n_fuselage_accelerometers) = c_motion.v;
  Y.template segment<3>(L.y() + L.n_fuselage_accelerometers + 3) = w_F;

  if (summary) {
    summary->thrust_coefficient = C_T;
    summary->roll_coefficient = C_s;
    summary->pitch_coefficient = C_c;
    using std::sqrt;
    summary->advance_ratio = safe_sqrt(mu2);
    summary->inflow_ratio = lambda;
    summary->flap_1c = flap_1c;
    summary->flap_1s = flap_1s;
    summary->hub_force_F = Q_H;
    summary->hub_moment_F = M_H;
    summary->shaft_torque = -M_H.dot(z_R_F);
    summary->aerodynamic_torque = -M_aero_rotor.dot(z_R_F);
    summary->tail_rotor_thrust = model.has_tail_rotor() ? tail.thrust : T(0.0);
    summary->tail_rotor_torque = model.has_tail_rotor() ? tail.torque : T(0.0);
    summary->tail_rotor_thrust_coefficient = model.has_tail_rotor() ? tail.thrust_coefficient : T(0.0);
    summary->tail_rotor_inflow = model.has_tail_rotor() ? tail.lambda : T(0.0);
    summary->tail_rotor_converged = tail_converged;
    summary->tail_rotor_residual = tail_residual;
    // the terms of Q_total and L_total above, one by one (moments about m)
    ComponentLoads<T>& ld = summary->loads;
    ld.main_rotor = {Q_H, Vec3<T>(M_H + cross3(p_mh_F, Q_H))};
    ld.main_rotor_aero = {F_aero_rotor, Vec3<T>(M_aero_rotor + cross3(p_mh_F, F_aero_rotor))};
    ld.main_rotor_gravity = {F_gravity_rotor, Vec3<T>(M_gravity_rotor + cross3(p_mh_F, F_gravity_rotor))};
    ld.main_rotor_inertia = {
        Vec3<T>(ld.main_rotor.force_F - ld.main_rotor_aero.force_F - ld.main_rotor_gravity.force_F),
        Vec3<T>(ld.main_rotor.moment_m_F - ld.main_rotor_aero.moment_m_F - ld.main_rotor_gravity.moment_m_F)};
    ld.hub_moment_F = M_H;
    ld.hinge_offset_moment_F = M_offset;
    const Vec3<T> W_F = fuselage_mass * g_F;
    ld.fuselage_gravity = {W_F, cross3(p_mc_F, W_F)};
    ld.fuselage_inertia = {Vec3<T>(Q_IG - W_F), Vec3<T>(L_IG - cross3(p_mc_F, W_F))};
    ld.fuselage_aero = {aero.force_F, L_A};
    ld.mount = {Q_M, L_M};
    ld.tail_rotor = {Q_R, L_R};
    ld.tail_surface_count = static_cast<int>(std::min<size_t>(surfaces.size(), kMaxTailSurfaces));
  }
}

#define ROTORAD_INSTANTIATE_EVALUATE(T)                                                                       \
  template void evaluate<T>(const Model&, const Representation&, const VectorX<T>&, VectorX<T>&, VectorX<T>&, \
                            RotorSummary<T>*);
ROTORAD_FOR_EACH_SCALAR(ROTORAD_INSTANTIATE_EVALUATE)
#undef ROTORAD_INSTANTIATE_EVALUATE

}  // namespace rotorad
