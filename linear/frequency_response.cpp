#include "linear/frequency_response.h"
#include "core/case_error.h"
#include "core/units.h"

#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <stdexcept>

namespace rotorad::linear {

std::vector<double> log_frequencies(double lo, double hi, int n) {
  if (!(lo > 0.0) || !(hi > lo) || n < 2) throw std::invalid_argument("frequencies: need 0 < lo < hi and n >= 2");
  std::vector<double> w(n);
  for (int k = 0; k < n; ++k) w[k] = lo * std::pow(hi / lo, double(k) / (n - 1));
  return w;
}

FrequencyResponse frequency_response(const StateSpace& m, const std::string& input, const std::string& output,
                                     const std::vector<double>& omega) {
  const int i = index_of(m.inputs, input), o = index_of(m.outputs, output);
  if (i < 0) throw InvalidInput("frequency response: no input " + input);
  if (o < 0) throw InvalidInput("frequency response: no output " + output);
  FrequencyResponse fr{input, output, omega, {}, {}};
  const Eigen::VectorXcd b = m.B.col(i).cast<std::complex<double>>();
  const Eigen::RowVectorXcd c = m.C.row(o).cast<std::complex<double>>();
  double previous = 0.0;
  for (size_t k = 0; k < omega.size(); ++k) {
    Eigen::MatrixXcd M = -m.A.cast<std::complex<double>>();
    M.diagonal().array() += std::complex<double>(0.0, omega[k]);
    const std::complex<double> h = (c * Eigen::PartialPivLU<Eigen::MatrixXcd>(M).solve(b))(0) + m.D(o, i);
    fr.magnitude_db.push_back(20.0 * std::log10(std::abs(h)));
    double phase = units::rad_to_deg(std::arg(h));
    if (k > 0) {
      while (phase - previous > 180.0) phase -= 360.0;
      while (phase - previous < -180.0) phase += 360.0;
    }
    fr.phase_deg.push_back(phase);
    previous = phase;
  }
  return fr;
}

}  // namespace rotorad::linear
