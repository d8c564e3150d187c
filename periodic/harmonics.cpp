#include "periodic/harmonics.h"

#include "core/units.h"
#include "core/quadrature.h"
#include "linear/trim_linearization.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotorad::periodic {

namespace {

using units::kPi;

SystemMatrices zeros_like(const linear::StateSpace& s) {
  return {Eigen::MatrixXd::Zero(s.A.rows(), s.A.cols()), Eigen::MatrixXd::Zero(s.B.rows(), s.B.cols()),
          Eigen::MatrixXd::Zero(s.C.rows(), s.C.cols()), Eigen::MatrixXd::Zero(s.D.rows(), s.D.cols())};
}

void add(SystemMatrices& m, double w, const linear::StateSpace& s) {
  m.A += w * s.A, m.B += w * s.B, m.C += w * s.C, m.D += w * s.D;
}

void add(SystemMatrices& m, double w, const SystemMatrices& s) {
  m.A += w * s.A, m.B += w * s.B, m.C += w * s.C, m.D += w * s.D;
}

}  // namespace

linear::StateSpace HarmonicModel::at(double psi, int n_max) const {
  const int N = n_max < 0 ? harmonics() : std::min(n_max, harmonics());
  linear::StateSpace s;
  s.frame = frame;
  s.azimuth = psi;
  s.states = states, s.inputs = inputs, s.outputs = outputs;
  SystemMatrices m = mean;
  const double phase = 2.0 * kPi * psi / period;  // w_f t
  for (int n = 1; n <= N; ++n) {
    add(m, std::cos(n * phase), cosine[n - 1]);
    add(m, std::sin(n * phase), sine[n - 1]);
  }
  s.A = std::move(m.A), s.B = std::move(m.B), s.C = std::move(m.C), s.D = std::move(m.D);
  return s;
}

linear::StateSpace HarmonicModel::constant() const {
  linear::StateSpace s;
  s.frame = frame;
  s.azimuth = std::numeric_limits<double>::quiet_NaN();
  s.states = states, s.inputs = inputs, s.outputs = outputs;
  s.A = mean.A, s.B = mean.B, s.C = mean.C, s.D = mean.D;
  return s;
}

std::vector<std::pair<std::string, const Eigen::MatrixXd*>> HarmonicModel::named() const {
  std::vector<std::pair<std::string, const Eigen::MatrixXd*>> out;
  const char* letters[4] = {"A", "B", "C", "D"};
  auto pick = [](const SystemMatrices& m, int which) -> const Eigen::MatrixXd* {
    switch (which) {
      case 0: return &m.A;
      case 1: return &m.B;
      case 2: return &m.C;
      default: return &m.D;
    }
  };
  for (int w = 0; w < 4; ++w) {
    out.emplace_back(std::string(letters[w]) + "0", pick(mean, w));
    for (int n = 1; n <= harmonics(); ++n) {
      out.emplace_back(std::string(letters[w]) + std::to_string(n) + "c", pick(cosine[n - 1], w));
      out.emplace_back(std::string(letters[w]) + std::to_string(n) + "s", pick(sine[n - 1], w));
    }
  }
  return out;
}

HarmonicModel decompose(const std::function<linear::StateSpace(double psi)>& model_at, double period, int harmonics,
                        int points, HarmonicMethod method) {
  if (harmonics < 0) throw std::invalid_argument("harmonic decomposition: the harmonic order must be >= 0");
  if (points < 1) throw std::invalid_argument("harmonic decomposition: at least one azimuth point is needed");
  if (!(period > 0.0)) throw std::invalid_argument("harmonic decomposition: the period must be positive");
  const int nc = 2 * harmonics + 1;
  if (method == HarmonicMethod::kGalerkin && points < nc)
    throw std::invalid_argument("harmonic decomposition: " + std::to_string(points) + " azimuths cannot resolve " +
                                std::to_string(harmonics) + " harmonics (at least 2 N + 1 are needed)");
  std::vector<double> nodes, weights;
  gauss_legendre(points, nodes, weights);
  // basis phi = (1, cos theta, sin theta, cos 2 theta, ...) at the nodes, theta = w_f t
  Eigen::MatrixXd phi(nc, points);
  Eigen::VectorXd w(points);
  std::vector<double> psi(points);
  for (int k = 0; k < points; ++k) {
    psi[k] = 0.5 * period * (nodes[k] + 1.0);
    w(k) = 0.5 * weights[k];  // (1/T) int f dt = sum_k w_k f(t_k)
    const double theta = 2.0 * kPi * psi[k] / period;
    phi(0, k) = 1.0;
    for (int n = 1; n <= harmonics; ++n) phi(2 * n - 1, k) = std::cos(n * theta), phi(2 * n, k) = std::sin(n * theta);
  }
  // coefficient a = sum_k W(a, k) S(psi_k)
  Eigen::MatrixXd W;
  if (method == HarmonicMethod::kQuadrature) {
    W = phi * w.asDiagonal();
    W.bottomRows(nc - 1) *= 2.0;
  } else {
    const Eigen::MatrixXd G = phi * w.asDiagonal() * phi.transpose();
    W = G.ldlt().solve(Eigen::MatrixXd(phi * w.asDiagonal()));
  }
  HarmonicModel h;
  h.period = period;
  h.points = points;
  h.method = method;
  for (int k = 0; k < points; ++k) {
    const linear::StateSpace s = model_at(psi[k]);
    if (k == 0) {
      h.frame = s.frame;
      h.states = s.states, h.inputs = s.inputs, h.outputs = s.outputs;
      h.mean = zeros_like(s);
      h.cosine.assign(harmonics, h.mean);
      h.sine.assign(harmonics, h.mean);
    }
    add(h.mean, W(0, k), s);
    for (int n = 1; n <= harmonics; ++n) {
      add(h.cosine[n - 1], W(2 * n - 1, k), s);
      add(h.sine[n - 1], W(2 * n, k), s);
    }
  }
  return h;
}

HarmonicModel harmonic_model(const linear::Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                             int harmonics, int points, linear::Derivatives d, double step, HarmonicMethod method) {
  const double period = linear::fundamental_period(lin.frame(), hb.model().layout().nb);
  return decompose([&](double psi) { return linear::linearize_trim(lin, hb, V, psi, d, step); }, period, harmonics,
                   points, method);
}

double reconstruction_error(const HarmonicModel& h, const linear::StateSpace& direct, int harmonics) {
  const linear::StateSpace r = h.at(direct.azimuth, harmonics);
  if (r.A.rows() != direct.A.rows() || r.A.cols() != direct.A.cols())
    throw std::invalid_argument("reconstruction error: the models differ in size");
  double scale = 0.0, diff = 0.0;
  for (Eigen::Index j = 0; j < direct.A.cols(); ++j)
    for (Eigen::Index i = 0; i < direct.A.rows(); ++i) {
      scale = std::max(scale, std::abs(direct.A(i, j)));
      diff = std::max(diff, std::abs(r.A(i, j) - direct.A(i, j)));
    }
  return scale > 0.0 ? diff / scale : diff;
}

}  // namespace rotorad::periodic
