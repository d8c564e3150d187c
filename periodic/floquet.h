// Floquet analysis of the periodic linear model about a trim, x' = A(t) x with A(t + T) = A(t).
//
// Time: the blade-1 azimuth is psi = Omega t, so one fundamental period T_psi (azimuth, see
// linear::fundamental_period) lasts T = T_psi / Omega in the model's time unit (seconds for
// dimensional cases, 1/Omega for nondimensional ones) and w_f = 2 pi / T.
//
// Monodromy matrix Phi = Phi(T, 0) (the state-transition matrix over one period, from psi0):
// integrated from Phi(0) = I with Lobatto IIIA collocation (the implicit Runge-Kutta method
// collocating at the s Gauss-Lobatto points of each step, ends included; order 2 s - 2, A-stable;
// s = 4, order 6, by default), A(psi) evaluated exactly at the stage azimuths (3 new evaluations
// per step: the ends are shared). A(psi) is only piecewise smooth: the Jacobian of the section
// loads contains sign(U_T), so A jumps where a spanwise quadrature point enters or leaves reverse
// flow, and uniform steps then converge only to first order. The default is therefore adaptive
// bisection: every step is compared with its two half steps (max |R_2 - R_1| / max(1, max |R_2|)),
// accepted (as the two halves) when the difference is at most tolerance / initial_steps, and split
// otherwise; the error estimate is the sum of the accepted differences (each one the error of the
// coarser step, so an upper estimate of the accepted result's error). Because the step ends are
// collocation points, a jump anywhere inside a step is seen by the comparison (with Gauss points
// a jump just inside a step end can hide between the ends and the first node). With fixed uniform
// steps (MonodromyOptions::steps = N) the estimate is max |Phi_N - Phi_{N/2}| / max(1, max |Phi_N|).
//
// Multipliers mu (eigenvalues of Phi) and characteristic exponents eta = ln(mu) / T, defined
// only modulo i k w_f. The principal branch has -w_f/2 < Im eta <= w_f/2. Frequency-ambiguity
// rule: each exponent is shifted by the integer k that brings it nearest to a constant-coefficient
// eigenvalue (of A_0, the average of A over the period, same frame), the pairs being formed
// one-to-one, nearest first: for every pair (i, j) of principal exponent eta_i and eigenvalue
// lambda_j, k_ij = round((Im lambda_j - Im eta_i) / w_f) and d_ij = |eta_i + i k_ij w_f - lambda_j|;
// the pair with the smallest d_ij over all unmatched exponents and eigenvalues is fixed, and so on
// until every exponent has its eigenvalue. The rule keeps conjugate pairs conjugate (the
// distances are symmetric) and reproduces the eigenvalues of A_0 exactly when A is constant. The
// multipliers themselves are frame-independent: the rotating and nonrotating models are related
// by the periodic multiblade transform, so their exponents agree modulo i k Omega (the resolved
// representatives may differ by such a frame shift, as the A_0 of the two frames do).
#pragma once

#include "linear/linearizer.h"
#include "linear/modes.h"
#include "linear/state_space.h"
#include "trim/harmonic_balance.h"

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace rotorad::periodic {

struct MonodromyOptions {
  int steps = 0;                 // uniform steps over one period (even, >= 2); 0: adaptive bisection
  int initial_steps = 16;        // adaptive: initial uniform steps
  int max_depth = 40;            // adaptive: bisections of an initial step at most
  int max_evaluations = 200000;  // adaptive: no further bisection once A has been evaluated this often
  double tolerance = 1e-10;      // adaptive: error estimate to reach
  int points = 4;                // Lobatto points s per step (order 2 s - 2), 2..5
  double psi0 = 0.0;             // blade-1 azimuth where the period starts
};

struct Monodromy {
  Eigen::MatrixXd Phi;          // Phi(T, 0)
  int steps = 0;                // steps of Phi
  double smallest_step = 0.0;   // azimuth, rad
  double error_estimate = 0.0;  // see above
  int evaluations = 0;          // evaluations of A(psi), error estimate included
  bool converged = true;        // adaptive: every step met its tolerance within the depth and budget
};

// The monodromy matrix of x' = A(psi) x over `period` (azimuth, rad) with psi = omega t; A_at(psi)
// in the model's time unit. Throws std::invalid_argument for impossible options.
Monodromy monodromy(const std::function<Eigen::MatrixXd(double psi)>& A_at, double omega, double period,
                    const MonodromyOptions& options = {});

struct FloquetExponent {
  std::complex<double> multiplier;            // eigenvalue of Phi
  std::complex<double> principal;             // ln(multiplier) / T, -w_f/2 < Im <= w_f/2
  int shift = 0;                              // k of the frequency-ambiguity rule
  std::complex<double> exponent;              // principal + i k w_f
  double frequency = 0.0;                     // |exponent|
  double damping = 0.0;                       // -Re / |exponent| (as linear::Mode)
  std::string label;                          // dominant state of the Floquet eigenvector at psi0
  Eigen::VectorXcd vector;                    // eigenvector of Phi (largest displacement-equivalent entry 1)
  int constant_index = -1;                    // matched mode of the constant-coefficient model
  std::complex<double> constant_coefficient;  // its eigenvalue
  std::string constant_label;
};

struct FloquetAnalysis {
  std::string frame;
  std::vector<linear::Signal> states;
  double period_azimuth = 0.0;         // rad
  double period = 0.0;                 // T, model time unit
  double fundamental_frequency = 0.0;  // w_f = 2 pi / T
  double omega = 0.0;                  // rotor speed
  Monodromy monodromy;
  std::vector<FloquetExponent> exponents;    // sorted like linear::modes (frequency, then Im descending)
  std::vector<linear::Mode> constant_modes;  // modes of A_0
};

// The shifts k of the principal exponents by the rule above against the constant-coefficient
// eigenvalues (normally the same count), and optionally the index of each one's matched eigenvalue.
std::vector<int> resolve_shifts(const std::vector<std::complex<double>>& principal,
                                const std::vector<std::complex<double>>& constant, double fundamental_frequency,
                                std::vector<int>* matched = nullptr);

// The Floquet analysis of x' = A(psi) x with the constant-coefficient model `constant` (A_0 and
// the state names; linear::averaged_model or HarmonicModel::constant()).
FloquetAnalysis floquet(const std::function<Eigen::MatrixXd(double psi)>& A_at, const linear::StateSpace& constant,
                        double omega, double period, const MonodromyOptions& options = {},
                        double reference_speed = 1.0);  // for the labels, as linear::modes

// The Floquet analysis of the linear model about a harmonic-balance trim in the linearizer's
// frame over its fundamental period, against `constant` (A_0 of the same linearizer).
FloquetAnalysis floquet(const linear::Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                        const linear::StateSpace& constant, const MonodromyOptions& options = {},
                        linear::Derivatives d = linear::Derivatives::kAD, double step = 1e-5);

// The Floquet exponents side by side with the constant-coefficient eigenvalues they were matched to.
struct ExponentComparison {
  std::complex<double> floquet;
  std::complex<double> constant_coefficient;
  std::string label;           // Floquet eigenvector
  std::string constant_label;  // A_0 eigenvector
};
std::vector<ExponentComparison> side_by_side(const FloquetAnalysis& f);

// The distance between two exponents modulo i k w (w > 0): |Re a - Re b| and the imaginary
// difference wrapped into [-w/2, w/2], combined as a complex modulus.
double distance_modulo(std::complex<double> a, std::complex<double> b, double w);

}  // namespace rotorad::periodic
