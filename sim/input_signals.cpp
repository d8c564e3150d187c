#include "sim/input_signals.h"
#include "core/case_error.h"
#include "core/units.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace rotorad::sim {

namespace {

using units::kPi;

// The factor from the spec's amplitude to the signal's unit (inches for pilot inputs, rad for
// angle controls, the case's units otherwise); InvalidInput for a unit the input does not take.
double amplitude_scale(const InputSpec& spec, bool pilot, bool angle, double travel) {
  const auto refuse = [&](const char* what) { throw InvalidInput("input \"" + spec.text + "\": " + what); };
  switch (spec.unit) {
    case AmplitudeUnit::kDefault: return angle ? kPi / 180.0 : 1.0;
    case AmplitudeUnit::kInches:
      if (!pilot) refuse("inches only for pilot inputs");
      return 1.0;
    case AmplitudeUnit::kPercent:
      if (!pilot) refuse("percent only for pilot inputs");
      return travel / 100.0;
    case AmplitudeUnit::kDegrees:
      if (!angle) refuse("degrees only for angle controls");
      return kPi / 180.0;
    case AmplitudeUnit::kRadians:
      if (!angle) refuse("radians only for angle controls");
      return 1.0;
  }
  return 1.0;
}

// The value of a sampled series at t (samples scaled to the signal's unit).
std::function<double(double)> interpolated(std::shared_ptr<const std::vector<std::pair<double, double>>> series,
                                           double scale) {
  return [series, scale](double t) {
    const auto& p = *series;
    if (t < p.front().first) return 0.0;
    if (t >= p.back().first) return scale * p.back().second;
    const auto it = std::upper_bound(p.begin(), p.end(), t, [](double x, const auto& e) { return x < e.first; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    return scale * (a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first));
  };
}

}  // namespace

InputSignal make_input_signal(const InputSpec& spec, const MixerParameters& mixer,
                              const std::vector<std::string>& control_names) {
  const auto refuse = [&](const std::string& why) { throw InvalidInput("input \"" + spec.text + "\": " + why); };
  InputSignal s;
  s.name = spec.name;
  const auto in_mixer = std::find(mixer.inputs.begin(), mixer.inputs.end(), s.name);
  s.pilot = in_mixer != mixer.inputs.end();
  if (!s.pilot && std::find(control_names.begin(), control_names.end(), s.name) == control_names.end()) {
    std::string known;
    for (const auto& n : mixer.inputs) known += (known.empty() ? "" : ", ") + n;
    for (const auto& n : control_names) known += (known.empty() ? "" : ", ") + n;
    refuse("\"" + s.name + "\" is neither a pilot input nor a control of the simulation (" + known + ")");
  }
  const bool angle = !s.pilot && is_angle_input(s.name);
  const double travel = s.pilot ? mixer.travel(in_mixer - mixer.inputs.begin()) : 0.0;
  // An input larger than the stick's whole travel, or a control angle beyond 90 deg, is not a
  // perturbation about trim the model can follow (the integration would crawl or diverge).
  const auto check_peak = [&](double peak) {
    if (s.pilot && peak > travel)
      refuse(std::to_string(peak) + " in exceeds the whole travel of " + s.name + " (" + std::to_string(travel) +
             " in)");
    if (angle && peak > 0.5 * kPi) refuse(s.name + " more than 90 deg from trim");
    s.peak = peak;
  };

  if (spec.shape == InputShape::kSamples) {
    if (spec.samples.empty()) refuse("no samples");
    const double scale = angle ? kPi / 180.0 : 1.0;  // inches, degrees or case units
    auto series = std::make_shared<const std::vector<std::pair<double, double>>>(spec.samples);
    double peak = 0.0;
    for (const auto& sample : *series) peak = std::max(peak, std::abs(sample.second) * scale);
    check_peak(peak);
    s.description = s.name + " from " + spec.samples_source;
    s.breaks = {series->front().first, series->back().first};
    s.value = interpolated(series, scale);
    return s;
  }

  if (!std::isfinite(spec.amplitude)) refuse("the amplitude must be finite");
  const double amp = amplitude_scale(spec, s.pilot, angle, travel) * spec.amplitude;
  check_peak(std::abs(amp));
  const double t0 = spec.start, w = spec.width;
  if (!(std::isfinite(t0) && t0 >= 0.0)) refuse("the start time must be >= 0");
  if (spec.shape != InputShape::kStep && !(std::isfinite(w) && w > 0.0)) refuse("the width must be > 0");
  s.description = spec.text;
  switch (spec.shape) {
    case InputShape::kStep:
      s.breaks = {t0};
      s.value = [=](double t) { return t >= t0 ? amp : 0.0; };
      break;
    case InputShape::kPulse:
      s.breaks = {t0, t0 + w};
      s.value = [=](double t) { return t >= t0 && t < t0 + w ? amp : 0.0; };
      break;
    case InputShape::kDoublet:
      s.breaks = {t0, t0 + w, t0 + 2.0 * w};
      s.value = [=](double t) { return t < t0 ? 0.0 : t < t0 + w ? amp : t < t0 + 2.0 * w ? -amp : 0.0; };
      break;
    case InputShape::kRamp:
      s.breaks = {t0, t0 + w};
      s.value = [=](double t) { return t < t0 ? 0.0 : t < t0 + w ? amp * (t - t0) / w : amp; };
      break;
    case InputShape::kSweep: {
      const double f0 = spec.f0, f1 = spec.f1;
      if (!(f0 >= 0.0 && std::isfinite(f0)) || !(f1 > 0.0 && std::isfinite(f1))) refuse("frequencies must be >= 0");
      s.breaks = {t0, t0 + w};
      s.value = [=](double t) {
        if (t < t0 || t > t0 + w) return 0.0;
        const double tau = t - t0;
        return amp * std::sin(2.0 * kPi * (f0 * tau + 0.5 * (f1 - f0) * tau * tau / w));
      };
      break;
    }
    case InputShape::kSamples: break;  // (above)
  }
  return s;
}

std::vector<double> input_breaks(const std::vector<InputSignal>& signals) {
  std::vector<double> b;
  for (const auto& s : signals) b.insert(b.end(), s.breaks.begin(), s.breaks.end());
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}
Eigen::VectorXd control_deltas(const std::vector<InputSignal>& signals, const MixerParameters& mixer,
                               const std::vector<std::string>& control_names, double t) {
  Eigen::VectorXd du = Eigen::VectorXd::Zero(control_names.size());
  Eigen::VectorXd inches = Eigen::VectorXd::Zero(mixer.inputs.size());
  bool pilot = false;
  for (const auto& s : signals) {
    // a signal named like an input of the list goes there directly (e.g. a pilot input in
    // inches that is also a command of a closed loop's precompensator); otherwise a pilot input
    // goes through the mixer gain
    const auto direct = std::find(control_names.begin(), control_names.end(), s.name);
    if (direct != control_names.end()) {
      du(direct - control_names.begin()) += s.value(t);
    } else if (s.pilot) {
      inches(std::find(mixer.inputs.begin(), mixer.inputs.end(), s.name) - mixer.inputs.begin()) += s.value(t);
      pilot = true;
    } else {
      throw InvalidInput("input " + s.name + ": not an input of the simulation");
    }
  }
  if (pilot) {
    const Eigen::VectorXd dc = mixer.gain * inches;
    for (size_t k = 0; k < mixer.controls.size(); ++k) {
      const auto it = std::find(control_names.begin(), control_names.end(), mixer.controls[k]);
      if (it == control_names.end())
        throw std::invalid_argument("pilot inputs drive " + mixer.controls[k] +
                                    ", which the simulation does not select");
      du(it - control_names.begin()) += dc(k);
    }
  }
  return du;
}

}  // namespace rotorad::sim
