// Linearization benchmark: the UH-60A full linear model (flap and lag of four blades, fuselage,
// inflow; nonrotating) about the 100 kt trim, at one azimuth and averaged over MPTLIN = 20
// azimuths, with the exact AD Jacobian and with the seed's central differences (eq. 225). Also
// reports how far the FD model is from the AD one. Median of --repeats runs; JSON to stdout.
#include "io/model_from_case.h"
#include "core/heap_policy.h"
#include "linear/trim_linearization.h"
#include "periodic/floquet.h"
#include "periodic/harmonics.h"
#include "trim/trim_run.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

using namespace rotorad;

namespace {

double median_seconds(int repeats, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  rotorad::tune_heap_for_repeated_solves();  // as the CLI does (core/heap_policy.h)
  int repeats = 9;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).rfind("--repeats=", 0) == 0) repeats = std::max(1, std::atoi(argv[i] + 10));
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  trim::FlightCondition f;
  f.speed = 100.0 * 1.6878098571;
  const trim::HarmonicBalance hb(model, c.trim, f);
  const trim::TrimRun run = trim::run_trim(hb, {});
  if (!run.converged()) {
    std::cerr << "trim did not converge\n";
    return 1;
  }
  const linear::Linearizer lin(model, c.linearization.selection, linear::Frame::kNonrotating);
  const double step = c.linearization.perturbation;
  const int points = c.linearization.azimuth_points;
  nlohmann::json out;
  out["case"] = "uh60a";
  out["states"] = lin.states().size();
  out["inputs"] = lin.inputs().size();
  out["points"] = points;
  out["repeats"] = repeats;
  linear::StateSpace ad, fd;
  out["one_azimuth_ad_seconds"] =
      median_seconds(repeats, [&] { ad = linear::linearize_trim(lin, hb, run.result.V, 0.3); });
  out["one_azimuth_fd_seconds"] = median_seconds(repeats, [&] {
    fd = linear::linearize_trim(lin, hb, run.result.V, 0.3, linear::Derivatives::kCentralDifference, step);
  });
  out["fd_max_relative_difference_A"] = (ad.A - fd.A).cwiseAbs().maxCoeff() / ad.A.cwiseAbs().maxCoeff();
  out["averaged_ad_seconds"] =
      median_seconds(repeats, [&] { ad = linear::averaged_model(lin, hb, run.result.V, points); });
  out["averaged_fd_seconds"] = median_seconds(repeats, [&] {
    fd = linear::averaged_model(lin, hb, run.result.V, points, linear::Derivatives::kCentralDifference, step);
  });
  // the periodic model: harmonics (2, from the 20 azimuths) and the Floquet monodromy with a fixed
  // number of steps (64 Lobatto steps), so that AD and FD do the same work apart from derivatives
  periodic::HarmonicModel h_ad, h_fd;
  out["harmonics_ad_seconds"] =
      median_seconds(repeats, [&] { h_ad = periodic::harmonic_model(lin, hb, run.result.V, 2, points); });
  out["harmonics_fd_seconds"] = median_seconds(repeats, [&] {
    h_fd = periodic::harmonic_model(lin, hb, run.result.V, 2, points, linear::Derivatives::kCentralDifference, step);
  });
  periodic::MonodromyOptions mo;
  mo.steps = 64;
  const int floquet_repeats = std::max(1, repeats / 3);
  periodic::FloquetAnalysis f_ad, f_fd;
  out["floquet_steps"] = mo.steps;
  out["floquet_ad_seconds"] =
      median_seconds(floquet_repeats, [&] { f_ad = periodic::floquet(lin, hb, run.result.V, h_ad.constant(), mo); });
  out["floquet_fd_seconds"] = median_seconds(floquet_repeats, [&] {
    f_fd = periodic::floquet(lin, hb, run.result.V, h_fd.constant(), mo, linear::Derivatives::kCentralDifference, step);
  });
  out["floquet_max_monodromy_difference"] = (f_ad.monodromy.Phi - f_fd.monodromy.Phi).cwiseAbs().maxCoeff();
  std::cout << out.dump(2) << "\n";
  return 0;
}
