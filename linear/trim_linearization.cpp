#include "linear/trim_linearization.h"

#include "core/units.h"
#include "core/layout.h"
#include "core/quadrature.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotorad::linear {

namespace {
using units::kPi;
}

double fundamental_period(Frame frame, int nb) {
  if (frame == Frame::kRotating) return 2.0 * kPi;
  return nb % 2 == 1 ? 2.0 * kPi / nb : 4.0 * kPi / nb;
}

Eigen::VectorXd trim_point(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                           double psi) {
  return lin.from_rotating(hb.state_at(V, psi));
}

StateSpace linearize_trim(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V, double psi,
                          Derivatives d, double step) {
  return lin.linearize(trim_point(lin, hb, V, psi), d, step);
}

StateSpace linearize_trim_with_tangents(const Linearizer& lin, const trim::HarmonicBalance& hb,
                                        const Eigen::VectorXd& V, const Eigen::MatrixXd& dV, double psi,
                                        const Model& evaluated, std::vector<StateSpaceTangent>& tangents) {
  const Eigen::VectorXd XR = hb.state_at(V, psi);
  const Eigen::MatrixXd dXR = hb.state_tangents_at(V, dV, psi);
  Eigen::MatrixXd dX(XR.size(), dV.cols());
  for (Eigen::Index t = 0; t < dV.cols(); ++t) dX.col(t) = lin.from_rotating_tangent(XR, dXR.col(t));
  return LinearizerTangents(lin).linearize_with_tangents(lin.from_rotating(XR), dX, evaluated, tangents);
}

namespace {

struct Azimuth {
  double psi, weight;
};
// The Gauss-Legendre nodes over one fundamental period, with weights that sum to 1.
std::vector<Azimuth> period_azimuths(const Linearizer& lin, int blade_count, int points) {
  std::vector<double> nodes, weights;
  gauss_legendre(points, nodes, weights);
  const double period = fundamental_period(lin.frame(), blade_count);
  std::vector<Azimuth> out;
  for (int k = 0; k < points; ++k)
    out.push_back({0.5 * period * (nodes[k] + 1.0), 0.5 * weights[k]});  // (weights sum to 2 on [-1, 1])
  return out;
}

// The Gauss-Legendre average of at(psi, tangents) over one fundamental period, and of the
// tangents alongside when given.
template <class At>
StateSpace average_over_period(const Linearizer& lin, const trim::HarmonicBalance& hb, int points, At at,
                               std::vector<StateSpaceTangent>* tangents) {
  StateSpace avg;
  std::vector<StateSpaceTangent> point_tangents;
  const std::vector<Azimuth> azimuths = period_azimuths(lin, hb.model().layout().nb, points);
  for (int k = 0; k < points; ++k) {
    const Azimuth& a = azimuths[static_cast<size_t>(k)];
    const StateSpace s = at(a.psi, tangents ? &point_tangents : nullptr);
    const double w = a.weight;
    if (k == 0) {
      avg = s;
      avg.A *= w, avg.B *= w, avg.C *= w, avg.D *= w;
      if (tangents) {
        *tangents = point_tangents;
        for (StateSpaceTangent& t : *tangents) t.A *= w, t.B *= w, t.C *= w, t.D *= w;
      }
    } else {
      avg.A += w * s.A, avg.B += w * s.B, avg.C += w * s.C, avg.D += w * s.D;
      if (tangents)
        for (size_t t = 0; t < point_tangents.size(); ++t) {
          (*tangents)[t].A += w * point_tangents[t].A, (*tangents)[t].B += w * point_tangents[t].B;
          (*tangents)[t].C += w * point_tangents[t].C, (*tangents)[t].D += w * point_tangents[t].D;
        }
    }
  }
  avg.azimuth = std::numeric_limits<double>::quiet_NaN();
  return avg;
}

}  // namespace

StateSpace averaged_model_with_tangents(const Linearizer& lin, const trim::HarmonicBalance& hb,
                                        const Eigen::VectorXd& V, const Eigen::MatrixXd& dV, int points,
                                        const Model& evaluated, std::vector<StateSpaceTangent>& tangents) {
  return average_over_period(
      lin, hb, points,
      [&](double psi, std::vector<StateSpaceTangent>* t) {
        return linearize_trim_with_tangents(lin, hb, V, dV, psi, evaluated, *t);
      },
      &tangents);
}

StateSpace averaged_model(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V, int points,
                          Derivatives d, double step) {
  return average_over_period(
      lin, hb, points,
      [&](double psi, std::vector<StateSpaceTangent>*) { return linearize_trim(lin, hb, V, psi, d, step); }, nullptr);
}

TrimJacobians::TrimJacobians(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                             std::optional<double> psi, int points)
    : lin_(&lin), hb_(&hb), V_(V) {
  const auto at = [&](double p, std::vector<StateSpaceTangent>*) {
    psi_.push_back(p);
    jacobians_.push_back(lin.jacobian_at(trim_point(lin, hb, V, p)));
    return lin.linear_model(jacobians_.back());
  };
  if (psi) {
    model_ = at(*psi, nullptr);
    weight_ = {1.0};
  } else {
    model_ = average_over_period(lin, hb, points, at, nullptr);
    for (const Azimuth& a : period_azimuths(lin, hb.model().layout().nb, points)) weight_.push_back(a.weight);
  }
}

void TrimJacobians::set_forms(const BilinearForms& forms) {
  forms_.clear();
  for (const Linearizer::JacobianAt& J : jacobians_) forms_.push_back(LinearizerTangents(*lin_).forms_at(J, forms));
}

Eigen::MatrixXcd TrimJacobians::tangents(const std::vector<TrimTangentPass>& passes) const {
  if (forms_.size() != psi_.size()) throw std::logic_error("TrimJacobians: set_forms first");
  Eigen::MatrixXcd sum;
  for (size_t k = 0; k < psi_.size(); ++k) {
    const Eigen::VectorXd XR = hb_->state_at(V_, psi_[k]);
    std::vector<TangentPass> at(passes.size());
    for (size_t p = 0; p < passes.size(); ++p) {
      const Eigen::MatrixXd dXR = hb_->state_tangents_at(V_, passes[p].dV, psi_[k]);
      at[p].evaluated = passes[p].evaluated;
      at[p].dX.resize(XR.size(), passes[p].dV.cols());
      for (Eigen::Index t = 0; t < passes[p].dV.cols(); ++t)
        at[p].dX.col(t) = lin_->from_rotating_tangent(XR, dXR.col(t));
    }
    const Eigen::MatrixXcd f = LinearizerTangents(*lin_).bilinear_tangents(forms_[k], at);
    if (k == 0) sum = Eigen::MatrixXcd::Zero(f.rows(), f.cols());
    sum += weight_[k] * f;
  }
  return sum;
}

Eigen::VectorXcd TrimJacobians::functional(const Linearizer& other, const trim::HarmonicBalance& other_balance) const {
  if (forms_.size() != psi_.size()) throw std::logic_error("TrimJacobians: set_forms first");
  Eigen::VectorXcd sum;
  for (size_t k = 0; k < psi_.size(); ++k) {
    const Eigen::VectorXcd f = LinearizerTangents(*lin_).bilinear_functional(
        forms_[k], other_balance.model(), trim_point(other, other_balance, V_, psi_[k]));
    if (k == 0) sum = Eigen::VectorXcd::Zero(f.size());
    sum += weight_[k] * f;
  }
  return sum;
}

}  // namespace rotorad::linear
