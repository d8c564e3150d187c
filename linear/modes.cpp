#include "linear/modes.h"
#include "core/case_error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace rotorad::linear {

int dominant_state(const Eigen::VectorXcd& v, const std::vector<Signal>& states, double frequency,
                   double reference_speed, bool* strip_rate) {
  int dominant = 0;
  double largest = -1.0;
  bool strip = false;
  for (int i = 0; i < v.size(); ++i) {
    const std::string n = i < static_cast<int>(states.size()) ? states[i].name : std::string();
    const bool rate = n.size() > 4 && n.compare(n.size() - 4, 4, "_dot") == 0;
    const bool has_displacement = rate && index_of(states, n.substr(0, n.size() - 4)) >= 0;
    double size = std::abs(v(i));
    if (has_displacement) {
      // a floor keeps round-off in the rates of (near-)zero roots such as the heading from deciding
      size /= std::max(frequency, 1e-3);
    } else if (i < static_cast<int>(states.size()) && states[i].frame == "inertial" && reference_speed > 0.0) {
      size /= reference_speed;
    }
    if (size > largest) largest = size, dominant = i, strip = has_displacement;
  }
  if (strip_rate) *strip_rate = strip;
  return dominant;
}

std::vector<Mode> modes(const StateSpace& model, double reference_speed) {
  std::vector<Mode> out;
  if (model.A.rows() == 0) return out;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(model.A, true);
  if (es.info() != Eigen::Success) throw OperationFailed("eigen-analysis did not converge");
  for (int k = 0; k < model.A.rows(); ++k) {
    Mode m;
    m.eigenvalue = es.eigenvalues()(k);
    m.frequency = std::abs(m.eigenvalue);
    m.damping = m.frequency > 0.0 ? -m.eigenvalue.real() / m.frequency : 0.0;
    m.vector = es.eigenvectors().col(k);
    bool strip = false;
    const int dominant = dominant_state(m.vector, model.states, m.frequency, reference_speed, &strip);
    if (std::abs(m.vector(dominant)) > 0.0) m.vector /= m.vector(dominant);
    std::string label = model.states[dominant].name;
    if (strip) label.resize(label.size() - 4);
    m.label = label;
    out.push_back(std::move(m));
  }
  std::stable_sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) {
    if (std::abs(a.frequency - b.frequency) > 1e-12 * (1.0 + a.frequency)) return a.frequency < b.frequency;
    return a.eigenvalue.imag() > b.eigenvalue.imag();
  });
  return out;
}

}  // namespace rotorad::linear
