#include "linear/modes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace rotorad::linear {

std::vector<Mode> modes(const StateSpace& model, double reference_speed) {
  std::vector<Mode> out;
  if (model.A.rows() == 0) return out;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(model.A, true);
  if (es.info() != Eigen::Success) throw std::runtime_error("eigen-analysis did not converge");
  for (int k = 0; k < model.A.rows(); ++k) {
    Mode m;
    m.eigenvalue = es.eigenvalues()(k);
    m.frequency = std::abs(m.eigenvalue);
    m.damping = m.frequency > 0.0 ? -m.eigenvalue.real() / m.frequency : 0.0;
    m.vector = es.eigenvectors().col(k);
    // comparable sizes (see the header)
    int dominant = 0;
    double largest = -1.0;
    std::vector<bool> strip(m.vector.size(), false);
    for (int i = 0; i < m.vector.size(); ++i) {
      const std::string& n = model.states[i].name;
      const bool rate = n.size() > 4 && n.compare(n.size() - 4, 4, "_dot") == 0;
      double size = std::abs(m.vector(i));
      if (rate && index_of(model.states, n.substr(0, n.size() - 4)) >= 0) {
        strip[i] = true;
        if (m.frequency > 0.0) size /= m.frequency;
      } else if (model.states[i].frame == "inertial" && reference_speed > 0.0) {
        size /= reference_speed;
      }
      if (size > largest) largest = size, dominant = i;
    }
    if (std::abs(m.vector(dominant)) > 0.0) m.vector /= m.vector(dominant);
    std::string label = model.states[dominant].name;
    if (strip[dominant]) label.resize(label.size() - 4);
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
