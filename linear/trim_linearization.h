// Linear models about a harmonic-balance trim: at a blade azimuth, or the constant-coefficient
// model averaged over the fundamental period (the seed's A_0 of eq. 227, exact in hover in
// nonrotating coordinates).
#pragma once

#include "linear/linearizer.h"
#include "linear/linearizer_tangents.h"
#include "trim/harmonic_balance.h"

#include <optional>
#include <vector>

namespace rotorad::linear {

// The fundamental period in blade-1 azimuth (seed, Linearization): nonrotating coordinates
// 2 pi / nb for odd nb and 4 pi / nb for even nb (omega_f = nb Omega or nb Omega / 2); rotating
// coordinates one revolution.
double fundamental_period(Frame frame, int blade_count);

// The trimmed model input at blade-1 azimuth psi in the linearizer's representation.
Eigen::VectorXd trim_point(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                           double psi);

// The linear model at blade-1 azimuth psi.
StateSpace linearize_trim(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V, double psi,
                          Derivatives d = Derivatives::kAD, double step = 1e-5);

// The average of A, B, C, D over one fundamental period by Gauss-Legendre quadrature with
// `points` azimuths (MPTLIN).
StateSpace averaged_model(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V, int points,
                          Derivatives d = Derivatives::kAD, double step = 1e-5);

// The same with exact derivatives along the trim's tangents (LinearizerTangents::linearize_with_tangents):
// tangent t moves the trim unknowns by dV.col(t) and, where `evaluated` is a seeded copy of the
// model, its coefficient t by 1. tangents receives one per column of dV (at most
// kTangentDirections).
StateSpace linearize_trim_with_tangents(const Linearizer& lin, const trim::HarmonicBalance& hb,
                                        const Eigen::VectorXd& V, const Eigen::MatrixXd& dV, double psi,
                                        const Model& evaluated, std::vector<StateSpaceTangent>& tangents);
StateSpace averaged_model_with_tangents(const Linearizer& lin, const trim::HarmonicBalance& hb,
                                        const Eigen::VectorXd& V, const Eigen::MatrixXd& dV, int points,
                                        const Model& evaluated, std::vector<StateSpaceTangent>& tangents);

// Tangents of the trim unknowns (dV, at most kTangentDirections columns) and the model that carries
// their coefficients (a seeded copy, ad/parameter_seeding.h, or the model itself).
struct TrimTangentPass {
  const Model* evaluated = nullptr;
  Eigen::MatrixXd dV;
};

// The trim's linear model at one azimuth or averaged over the period (as linearize_trim and
// averaged_model), with the Jacobians it came from kept for bilinear forms of it (the
// derivatives of its eigenvalues without dA, linear::FormsAt): the same forms at every
// azimuth, their derivatives weighted as the average.
class TrimJacobians {
 public:
  // psi: the azimuth; without it the average over `points` azimuths.
  TrimJacobians(const Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                std::optional<double> psi, int points);
  const StateSpace& model() const { return model_; }
  // Forms on model()'s states, prepared at every azimuth.
  void set_forms(const BilinearForms& forms);
  // The forms' derivatives along the passes' tangents (LinearizerTangents::bilinear_tangents): rows the
  // forms, columns the tangents in order.
  Eigen::MatrixXcd tangents(const std::vector<TrimTangentPass>& passes) const;
  // LinearizerTangents::bilinear_functional of another model at its trim states for V (its linearizer and
  // harmonic balance: a case rebuilt at another value of a parameter).
  Eigen::VectorXcd functional(const Linearizer& other, const trim::HarmonicBalance& other_balance) const;

 private:
  const Linearizer* lin_;
  const trim::HarmonicBalance* hb_;
  Eigen::VectorXd V_;
  std::vector<double> psi_, weight_;
  std::vector<Linearizer::JacobianAt> jacobians_;
  std::vector<FormsAt> forms_;
  StateSpace model_;
};

}  // namespace rotorad::linear
