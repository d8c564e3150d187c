#include "sim/input_signals.h"
#include "core/case_error.h"
#include "core/units.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace rotorad::sim {

namespace {

using units::kPi;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep)
      out.push_back(cur), cur.clear();
    else
      cur += c;
  }
  out.push_back(cur);
  return out;
}

double number(const std::string& text, const std::string& spec, const std::string& what) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) throw InvalidInput(text);
    return v;
  } catch (const std::exception&) {
    throw InvalidInput("input \"" + spec + "\": " + what + " \"" + text + "\" is not a number");
  }
}

double seconds(std::string text, const std::string& spec, const std::string& what) {
  if (!text.empty() && text.back() == 's') text.pop_back();
  const double v = number(text, spec, what);
  if (v < 0.0) throw InvalidInput("input \"" + spec + "\": " + what + " must be >= 0");
  return v;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

InputSignal parse_input(const std::string& spec, const MixerParameters& mixer,
                        const std::vector<std::string>& control_names) {
  const auto parts = split(spec, ':');
  if (parts.size() < 3) throw InvalidInput("input \"" + spec + "\": expected NAME:KIND:...");
  InputSignal s;
  s.name = parts[0];
  const auto in_mixer = std::find(mixer.inputs.begin(), mixer.inputs.end(), s.name);
  s.pilot = in_mixer != mixer.inputs.end();
  if (!s.pilot && std::find(control_names.begin(), control_names.end(), s.name) == control_names.end()) {
    std::string known;
    for (const auto& n : mixer.inputs) known += (known.empty() ? "" : ", ") + n;
    for (const auto& n : control_names) known += (known.empty() ? "" : ", ") + n;
    throw InvalidInput("input \"" + spec + "\": \"" + s.name +
                       "\" is neither a pilot input nor a control of the simulation (" + known + ")");
  }
  const std::string kind = parts[1];
  if (kind != "csv" && kind != "step" && kind != "pulse" && kind != "doublet" && kind != "ramp" && kind != "sweep")
    throw InvalidInput("input \"" + spec + "\": unknown kind \"" + kind +
                       "\"; expected step, pulse, doublet, ramp, sweep or csv");
  // An input larger than the stick's whole travel, or a control angle beyond 90 deg, is not a
  // perturbation about trim the model can follow (the integration would crawl or diverge).
  const auto check_peak = [&](double peak) {
    if (s.pilot) {
      const double travel = mixer.travel(in_mixer - mixer.inputs.begin());
      if (peak > travel)
        throw InvalidInput("input \"" + spec + "\": " + std::to_string(peak) + " in exceeds the whole travel of " +
                           s.name + " (" + std::to_string(travel) + " in)");
    } else if (is_angle_input(s.name) && peak > 0.5 * kPi) {
      throw InvalidInput("input \"" + spec + "\": " + s.name + " more than 90 deg from trim");
    }
    s.peak = peak;
  };
  if (kind == "csv") {
    std::string path = spec.substr(parts[0].size() + parts[1].size() + 2);
    std::ifstream in(path);
    if (!in) throw InvalidInput("input \"" + spec + "\": cannot open " + path);
    auto series = std::make_shared<std::vector<std::pair<double, double>>>();
    std::string line;
    int row = 0;
    while (std::getline(in, line)) {
      ++row;
      if (line.empty() || line[0] == '#') continue;
      const auto cells = split(line, ',');
      if (cells.size() < 2) throw InvalidInput(path + ": line " + std::to_string(row) + ": expected time,value");
      double t = 0.0, v = 0.0;
      try {
        t = std::stod(cells[0]), v = std::stod(cells[1]);
      } catch (const std::exception&) {
        if (series->empty()) continue;  // a header line
        throw InvalidInput(path + ": line " + std::to_string(row) + ": not numbers");
      }
      if (!std::isfinite(t) || !std::isfinite(v))
        throw InvalidInput(path + ": line " + std::to_string(row) + ": not finite");
      if (!series->empty() && t <= series->back().first)
        throw InvalidInput(path + ": line " + std::to_string(row) + ": times must increase");
      series->emplace_back(t, v);
    }
    if (series->empty()) throw InvalidInput(path + ": no samples");
    const double scale = s.pilot || !is_angle_input(s.name) ? 1.0 : kPi / 180.0;  // inches, degrees or case units
    double peak = 0.0;
    for (const auto& sample : *series) peak = std::max(peak, std::abs(sample.second) * scale);
    check_peak(peak);
    s.description = s.name + " from " + path;
    s.breaks = {series->front().first, series->back().first};
    s.value = [series, scale](double t) {
      const auto& p = *series;
      if (t < p.front().first) return 0.0;
      if (t >= p.back().first) return scale * p.back().second;
      const auto it = std::upper_bound(p.begin(), p.end(), t, [](double x, const auto& e) { return x < e.first; });
      const auto& b = *it;
      const auto& a = *(it - 1);
      return scale * (a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first));
    };
    return s;
  }
  // AMP@T0[+WIDTH]
  const auto at = split(parts[2], '@');
  if (at.size() != 2) throw InvalidInput("input \"" + spec + "\": expected AMP@TIME");
  std::string amp_text = at[0];
  const bool angle = !s.pilot && is_angle_input(s.name);
  double scale = angle ? kPi / 180.0 : 1.0;
  if (ends_with(amp_text, "in")) {
    if (!s.pilot) throw InvalidInput("input \"" + spec + "\": inches only for pilot inputs");
    amp_text.resize(amp_text.size() - 2);
  } else if (ends_with(amp_text, "%")) {
    if (!s.pilot) throw InvalidInput("input \"" + spec + "\": percent only for pilot inputs");
    amp_text.resize(amp_text.size() - 1);
    scale = mixer.travel(in_mixer - mixer.inputs.begin()) / 100.0;
  } else if (ends_with(amp_text, "deg")) {
    if (!angle) throw InvalidInput("input \"" + spec + "\": degrees only for angle controls");
    amp_text.resize(amp_text.size() - 3);
  } else if (ends_with(amp_text, "rad")) {
    if (!angle) throw InvalidInput("input \"" + spec + "\": radians only for angle controls");
    amp_text.resize(amp_text.size() - 3);
    scale = 1.0;
  }
  const double amp = scale * number(amp_text, spec, "amplitude");
  check_peak(std::abs(amp));
  const auto times = split(at[1], '+');
  const double t0 = seconds(times[0], spec, "start time");
  const bool needs_width = kind != "step";
  if (needs_width && times.size() != 2) throw InvalidInput("input \"" + spec + "\": " + kind + " needs AMP@T0+WIDTH");
  if (!needs_width && times.size() != 1) throw InvalidInput("input \"" + spec + "\": a step is AMP@T0");
  const double w = needs_width ? seconds(times[1], spec, "width") : 0.0;
  if (needs_width && !(w > 0.0)) throw InvalidInput("input \"" + spec + "\": the width must be > 0");
  s.description = spec;
  if (kind == "step") {
    s.breaks = {t0};
    s.value = [=](double t) { return t >= t0 ? amp : 0.0; };
  } else if (kind == "pulse") {
    s.breaks = {t0, t0 + w};
    s.value = [=](double t) { return t >= t0 && t < t0 + w ? amp : 0.0; };
  } else if (kind == "doublet") {
    s.breaks = {t0, t0 + w, t0 + 2.0 * w};
    s.value = [=](double t) { return t < t0 ? 0.0 : t < t0 + w ? amp : t < t0 + 2.0 * w ? -amp : 0.0; };
  } else if (kind == "ramp") {
    s.breaks = {t0, t0 + w};
    s.value = [=](double t) { return t < t0 ? 0.0 : t < t0 + w ? amp * (t - t0) / w : amp; };
  } else if (kind == "sweep") {
    if (parts.size() != 4) throw InvalidInput("input \"" + spec + "\": a sweep is AMP@T0+DURATION:F0-F1");
    const auto f = split(parts[3], '-');
    if (f.size() != 2) throw InvalidInput("input \"" + spec + "\": frequencies F0-F1 in Hz");
    const double f0 = number(f[0], spec, "start frequency"), f1 = number(f[1], spec, "end frequency");
    if (!(f0 >= 0.0) || !(f1 > 0.0)) throw InvalidInput("input \"" + spec + "\": frequencies must be >= 0");
    s.breaks = {t0, t0 + w};
    s.value = [=](double t) {
      if (t < t0 || t > t0 + w) return 0.0;
      const double tau = t - t0;
      return amp * std::sin(2.0 * kPi * (f0 * tau + 0.5 * (f1 - f0) * tau * tau / w));
    };
  }
  if (kind != "sweep" && parts.size() != 3) throw InvalidInput("input \"" + spec + "\": too many fields");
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
