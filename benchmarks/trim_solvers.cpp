// Trim solver benchmark: Ipopt with the exact sparse AD Jacobian against the seed's method
// (Powell hybrid with central differences) and the hybrid method with the AD Jacobian, for hover
// and 100 kt on uh60a and flt-rotor (advance ratio 0.25). Every solve starts from the same
// initial guess; the wall time is the median of --repeats solves in this one run (Ipopt's solves
// share a structure cache, so the median is a solve that does not probe the sparsity; the median
// of as many solves that probe, each with a fresh cache as `rotorad trim` has, is reported apart
// as "first"), the CPU time that of the thread. Writes JSON to stdout
// (benchmarks/make_trim_results.py turns it into TRIM_RESULTS.md).
//
//   --repeats=N           solves per solver and point (default 9)
//   --only=CASE/POINT/SOLVER   that one (e.g. "uh60a/100 kt/ipopt"), for perf record
//   --no-cache, --lbfgs   Ipopt as it was before its structure cache (probe at every solve; L-BFGS Hessian)
//   --sizes=MAX           the size study instead: flt-rotor at mu 0.25 with more harmonics (and
//                         azimuth points), from 22 unknowns up to MAX (default 320: 304 unknowns)
#include "io/model_from_case.h"
#include "core/heap_policy.h"
#include "trim/trim_jacobian.h"
#include "trim/trim_run.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

using namespace rotorad;

namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One solver on one harmonic balance, `repeats` times after a first solve (Ipopt: the one that
// probes the structure into the shared cache).
struct Variant {
  bool cache = true;   // false: every Ipopt solve probes the structure (the earlier behaviour)
  bool lbfgs = false;  // the feasibility problem with the L-BFGS Hessian (the earlier behaviour)
};

nlohmann::json measure(const trim::HarmonicBalance& hb, trim::TrimSolver s, int repeats, const Variant& v = {}) {
  trim::TrimRunOptions o;
  o.solver = s;
  if (v.cache) o.ipopt.structure_cache = std::make_shared<trim::TrimStructureCache>();
  o.ipopt.limited_memory_hessian = v.lbfgs;
  auto timed = [&](double& wall, double& cpu) {
    const double c0 = thread_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    trim::TrimRun run = trim::run_trim(hb, o);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu = thread_cpu_seconds() - c0;
    return run;
  };
  // a solve that probes (its own fresh cache, as `rotorad trim` does) and the repeated solves that
  // share one cache; medians of each
  auto cold = [&](double& wall, double& cpu) {
    trim::TrimRunOptions oc = o;
    if (v.cache) oc.ipopt.structure_cache = std::make_shared<trim::TrimStructureCache>();
    const double c0 = thread_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    trim::TrimRun run = trim::run_trim(hb, oc);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu = thread_cpu_seconds() - c0;
    return run;
  };
  double w0 = 0.0, c0 = 0.0;
  const trim::TrimRun first = cold(w0, c0);  // also warms the shared cache's code paths
  timed(w0, c0);                             // fills the shared cache
  // Ipopt as it was before its structure cache (probe at every solve, L-BFGS), interleaved with the others so that
  // the machine's load changes alike
  trim::TrimRunOptions ob = o;
  ob.ipopt.structure_cache.reset();
  ob.ipopt.limited_memory_hessian = true;
  trim::TrimRun before_run;
  std::vector<double> walls, cpus, first_walls, first_cpus, before_cpus;
  trim::TrimRun run = first;
  for (int r = 0; r < repeats; ++r) {
    double w = 0.0, c = 0.0;
    run = timed(w, c);
    walls.push_back(w), cpus.push_back(c);
    if (s == trim::TrimSolver::kIpopt) {
      cold(w, c);
      first_walls.push_back(w), first_cpus.push_back(c);
      const double b0 = thread_cpu_seconds();
      before_run = trim::run_trim(hb, ob);
      before_cpus.push_back(thread_cpu_seconds() - b0);
    }
  }
  if (first_walls.empty()) first_walls = walls, first_cpus = cpus, before_cpus = cpus;  // the hybrid method: no probe
  if (s != trim::TrimSolver::kIpopt) before_run = run;
  const double first_wall = median(first_walls), first_cpu = median(first_cpus);
  return {{"solver", rotorad::to_string(s)},
          {"converged", run.converged() && first.converged()},
          {"residual_norm", run.result.residual_norm},
          {"iterations", run.result.iterations},
          {"model_evaluations", run.result.model_evaluations},
          {"first_model_evaluations", first.result.model_evaluations},
          {"residual_evaluations", run.result.residual_evaluations},
          {"jacobian_evaluations", run.result.jacobian_evaluations},
          {"unknowns", hb.unknowns()},
          {"azimuth_points", hb.azimuth_points()},
          {"harmonics", hb.settings().harmonics},
          {"median_seconds", median(walls)},
          {"median_cpu_seconds", median(cpus)},
          {"first_seconds", first_wall},
          {"first_cpu_seconds", first_cpu},
          {"repeats", repeats},
          {"before_cpu_seconds", median(before_cpus)},
          {"before_model_evaluations", before_run.result.model_evaluations},
          {"before_iterations", before_run.result.iterations},
          // the largest difference from the first solve's unknowns: repeated solves agree
          {"max_unknown_change", (run.result.V - first.result.V).cwiseAbs().maxCoeff()}};
}

void add_structure(nlohmann::json& row, const trim::HarmonicBalance& hb) {
  const trim::TrimSparseJacobian J(hb, hb.initial_guess());
  row["jacobian_nonzeros"] = J.nonzeros();
  row["colours"] = J.colour_count();
}

}  // namespace

int main(int argc, char** argv) {
  rotorad::tune_heap_for_repeated_solves();  // as the CLI does (core/heap_policy.h)
  int repeats = 9;
  int max_size = 0;  // the size study, up to this many unknowns
  std::string only;
  Variant variant;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--repeats=", 0) == 0)
      repeats = std::max(1, std::atoi(argv[i] + 10));
    else if (a.rfind("--only=", 0) == 0)
      only = a.substr(7);
    else if (a == "--no-cache")
      variant.cache = false;
    else if (a == "--lbfgs")
      variant.lbfgs = true;
    else if (a == "--sizes")
      max_size = 320;
    else if (a.rfind("--sizes=", 0) == 0)
      max_size = std::max(1, std::atoi(argv[i] + 8));
    else {
      std::cerr << "bench_trim_solvers: unknown option " << a << "\n";
      return 2;
    }
  }
  const auto solvers = {trim::TrimSolver::kHybridFd, trim::TrimSolver::kHybridAd, trim::TrimSolver::kIpopt};
  nlohmann::json out = nlohmann::json::array();
  if (max_size > 0) {
    // flt-rotor (flap-lag-torsion) at mu 0.25: unknowns 7 + 3 (2 nh + 1); the azimuth points
    // grow with the harmonics (at least 2 nh + 2, the case's 30 below that). The case format
    // takes at most 20 harmonics (docs/case-format.md); above that the settings are set here on
    // the loaded case (the harmonic balance itself needs only 2 nh + 1 azimuths).
    for (const int nh : {2, 3, 6, 12, 20, 30, 40, 49}) {
      const int M = std::max(30, 2 * nh + 2);
      Case c = load_case("flt-rotor", {"trim.harmonics=" + std::to_string(std::min(nh, 20)),
                                       "trim.azimuth_points=" + std::to_string(M)});
      c.trim.harmonics = nh;
      const Model model = build_model(c);
      trim::FlightCondition f;
      f.speed = 0.25;
      const trim::HarmonicBalance hb(model, c.trim, f);
      if (hb.unknowns() > max_size && !out.empty()) break;
      // fewer repeats for the large systems (seconds each)
      const int reps = hb.unknowns() > 100 ? std::min(repeats, 2) : repeats;
      for (const trim::TrimSolver s : solvers) {
        nlohmann::json row = measure(hb, s, reps);
        row["case"] = "flt-rotor";
        row["point"] = "mu 0.25";
        add_structure(row, hb);
        std::cerr << "size " << hb.unknowns() << " " << rotorad::to_string(s) << " " << row["median_seconds"] << " s\n";
        out.push_back(row);
      }
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  struct Point {
    const char* name;
    const char* label;
    double speed;
  };  // speed in the case's unit
  const std::vector<Point> points = {{"uh60a", "hover", 0.0},
                                     {"uh60a", "100 kt", 100.0 * 1.6878098571},
                                     {"flt-rotor", "hover", 0.0},
                                     {"flt-rotor", "mu 0.25", 0.25}};
  for (const Point& p : points) {
    const Case c = load_case(p.name);
    const Model model = build_model(c);
    trim::FlightCondition f;
    f.speed = p.speed;
    const trim::HarmonicBalance hb(model, c.trim, f);
    for (const trim::TrimSolver s : solvers) {
      if (!only.empty() && only != std::string(p.name) + "/" + p.label + "/" + rotorad::to_string(s)) continue;
      nlohmann::json row = measure(hb, s, repeats, variant);
      row["case"] = p.name;
      row["point"] = p.label;
      add_structure(row, hb);
      out.push_back(row);
    }
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
