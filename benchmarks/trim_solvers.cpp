// Trim solver benchmark: Ipopt with the exact sparse AD Jacobian against the seed's method
// (Powell hybrid with central differences) and the hybrid method with the AD Jacobian, for hover
// and 100 kt on uh60a and flt-rotor (advance ratio 0.25). Every solve starts from the same
// initial guess; the wall time is the median of --repeats solves in this one run. Writes JSON
// to stdout (benchmarks/make_trim_results.py turns it into TRIM_RESULTS.md).
#include "io/model_from_case.h"
#include "trim/trim_run.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace rotorad;

int main(int argc, char** argv) {
  int repeats = 9;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).rfind("--repeats=", 0) == 0) repeats = std::max(1, std::atoi(argv[i] + 10));
  struct Point { const char* name; const char* label; double speed; };  // speed in the case's unit
  const std::vector<Point> points = {{"uh60a", "hover", 0.0},
                                     {"uh60a", "100 kt", 100.0 * 1.6878098571},
                                     {"flt-rotor", "hover", 0.0},
                                     {"flt-rotor", "mu 0.25", 0.25}};
  nlohmann::json out = nlohmann::json::array();
  for (const Point& p : points) {
    const Case c = load_case(p.name);
    const Model model = build_model(c);
    trim::FlightCondition f;
    f.speed = p.speed;
    const trim::HarmonicBalance hb(model, c.trim, f);
    for (const trim::TrimSolver s : {trim::TrimSolver::kHybridFd, trim::TrimSolver::kHybridAd, trim::TrimSolver::kIpopt}) {
      trim::TrimRunOptions o;
      o.solver = s;
      std::vector<double> times;
      trim::TrimRun run;
      for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        run = trim::run_trim(hb, o);
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      std::sort(times.begin(), times.end());
      out.push_back({{"case", p.name}, {"point", p.label}, {"solver", trim::to_string(s)},
                     {"converged", run.converged}, {"residual_norm", run.result.residual_norm},
                     {"iterations", run.result.iterations}, {"model_evaluations", run.result.model_evaluations},
                     {"residual_evaluations", run.result.residual_evaluations},
                     {"jacobian_evaluations", run.result.jacobian_evaluations},
                     {"unknowns", hb.unknowns()}, {"azimuth_points", hb.azimuth_points()},
                     {"median_seconds", times[times.size() / 2]}, {"repeats", repeats}});
    }
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
