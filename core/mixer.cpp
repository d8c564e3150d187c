#include "core/mixer.h"

#include <Eigen/LU>

namespace rotorad {

Eigen::VectorXd mixer_inches(const MixerParameters& m, const Eigen::VectorXd& controls) {
  return m.gain.fullPivLu().solve(controls - m.bias);
}

Eigen::VectorXd mixer_percent(const MixerParameters& m, const Eigen::VectorXd& controls) {
  return 100.0 * mixer_inches(m, controls).cwiseQuotient(m.travel);
}

Eigen::VectorXd mixer_controls(const MixerParameters& m, const Eigen::VectorXd& inches) {
  return m.bias + m.gain * inches;
}

}  // namespace rotorad
