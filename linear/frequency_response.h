// Frequency responses of a linear model, H(j w) = C (j w I - A)^-1 B + D, for chosen
// input/output pairs: magnitude in dB and phase in degrees (unwrapped along the frequency grid).
#pragma once

#include "linear/state_space.h"

#include <string>
#include <vector>

namespace rotorad::linear {

struct FrequencyResponse {
  std::string input, output;
  std::vector<double> omega;         // rad per time unit of the model
  std::vector<double> magnitude_db;  // 20 log10 |H|
  std::vector<double> phase_deg;     // unwrapped, starting within (-180, 180]
};

// Logarithmically spaced frequencies from lo to hi (both > 0), n >= 2 points.
std::vector<double> log_frequencies(double lo, double hi, int n);

// Throws InvalidInput naming a pair whose input or output does not exist.
FrequencyResponse frequency_response(const StateSpace& model, const std::string& input, const std::string& output,
                                     const std::vector<double>& omega);

}  // namespace rotorad::linear
