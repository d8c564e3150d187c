// Eigen-analysis of a linear model: eigenvalues with frequency and damping ratio, eigenvectors
// normalised to a unit largest component, and a label naming the dominant state.
#pragma once

#include "linear/state_space.h"

#include <complex>
#include <string>
#include <vector>

namespace rotorad::linear {

struct Mode {
  std::complex<double> eigenvalue;  // 1/time unit of the model
  double frequency = 0.0;           // |lambda| (natural frequency), same unit
  double damping = 0.0;             // -Re(lambda) / |lambda| (1 for a real stable root, -1 unstable)
  Eigen::VectorXcd vector;          // right eigenvector, scaled so that the dominant entry is 1
  std::string label;                // dominant state (see modes())
};

// All modes of A, sorted by increasing frequency, then by imaginary part (the positive member of
// a complex pair first). The label names the state with the largest entry once the entries are
// made comparable: a rate whose displacement is also a state counts as |v| / |lambda| (the
// displacement it implies), a velocity without a position state (R_m rates) as |v| / speed,
// with speed a reference speed of the model (e.g. Omega R), so that angles and advance-ratio-like
// velocities compete on equal terms.
std::vector<Mode> modes(const StateSpace& model, double reference_speed = 1.0);

// The index of the dominant entry of a mode shape by that rule (also used for Floquet vectors);
// `strip_rate` tells whether the label should drop the state's "_dot".
int dominant_state(const Eigen::VectorXcd& v, const std::vector<Signal>& states, double frequency,
                   double reference_speed, bool* strip_rate = nullptr);

}  // namespace rotorad::linear
