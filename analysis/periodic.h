// The periodic linear model about a trim as a library operation: the harmonics of A, B, C, D over
// the fundamental period (seed eq. 227-230) and, optionally, the Floquet analysis of the exact
// A(psi) beside the constant-coefficient eigenvalues (periodic/, docs/periodic.md).
#pragma once

#include "analysis/trim.h"
#include "linear/linearizer.h"
#include "periodic/floquet.h"
#include "periodic/harmonics.h"

#include <optional>
#include <string>

namespace rotorad::analysis {

struct PeriodicOptions {
  TrimOptions trim;
  linear::Frame frame = linear::Frame::kNonrotating;
  int harmonics = 2;
  int points = 0;  // Gauss-Legendre azimuths; 0: the case's linearization azimuth_points (MPTLIN)
  periodic::HarmonicMethod method = periodic::HarmonicMethod::kGalerkin;
  linear::Derivatives derivatives = linear::Derivatives::kAD;
  bool floquet = false;
  int floquet_steps = 0;             // uniform steps (even), 0: adaptive
  double floquet_tolerance = 1e-10;  // adaptive steps' error target

  // The checks that need no case, the trim's included: OptionError naming the option.
  void validate() const;
};

struct PeriodicModel {
  TrimSolution trim;
  periodic::HarmonicModel harmonics;
  int points = 0;
  double period_azimuth = 0.0;        // rad of blade-1 azimuth
  double rotor_speed = 0.0;           // Omega, rad per time unit
  std::string time_unit;              // "s" or "1/Omega"
  double check_azimuth = 0.0;         // where the reconstruction was checked against the direct model
  double reconstruction_error = 0.0;  // relative, on A
  std::optional<periodic::FloquetAnalysis> floquet;
  int floquet_lobatto_points = 0;
  PeriodicOptions options;
  double wall_seconds = 0.0;  // the decomposition and Floquet analysis, not the trim
};

// Trims, then decomposes. TrimNotConverged when the trim does not converge; OptionError for
// harmonics, points or steps that do not fit; CaseError for a selection that cannot be linearized.
PeriodicModel periodic_model(const Case& c, const Model& model, const PeriodicOptions& options);

}  // namespace rotorad::analysis
