// Real-time factor of the time integration (sim/integrator.h): the UH-60A with the case's
// [integration] selection (flap and lag of every blade, fuselage, three-state inflow) trimmed at
// 100 kt, integrated for 2 simulated seconds without input, with the case's TOLINT. Prints JSON:
// the real-time factor (simulated seconds per wall second; median and best of the repetitions),
// step counts and the split of the wall time between model evaluation, the mass-matrix AD, the
// linear solve and the integrator, for both integrators (Dormand-Prince 5(4), Verner 6(5)).
//
// Each z' costs one ad::jacobian call over the solved accelerations (ceil(n/8) AD passes that
// also give E at zero acceleration). "model_evaluation" is the share one double evaluation of E
// would cost (measured separately), "mass_matrix_ad" the rest of the AD time.
//
//   bench_simulation [seconds] [tolerance] [repetitions]
#include "ad/jacobian.h"
#include "io/case_file.h"
#include "io/model_from_case.h"
#include "sim/integrator.h"
#include "trim/harmonic_balance.h"
#include "trim/trim_run.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

using namespace rotorad;

int main(int argc, char** argv) {
  const double simulated = argc > 1 ? std::atof(argv[1]) : 2.0;
  const Case c = load_case("uh60a");
  const double tolerance = argc > 2 ? std::atof(argv[2]) : c.integration.tolerance;
  const int repetitions = argc > 3 ? std::atoi(argv[3]) : 3;
  const Model model = build_model(c);
  trim::FlightCondition f;
  f.speed = 100.0 * 1.6878098571;
  const trim::HarmonicBalance hb(model, c.trim, f);
  const trim::TrimRun run = trim::run_trim(hb, {});
  if (!run.converged) {
    std::cerr << "bench_simulation: the 100 kt trim did not converge\n";
    return 1;
  }
  const sim::Simulator s(model, c.integration.selection, hb.state_at(run.result.V, 0.0));
  const int points = std::max(2, static_cast<int>(simulated / c.integration.final_time * c.integration.output_points));

  // cost of one double evaluation of E (for the split)
  using Clock = std::chrono::steady_clock;
  Eigen::VectorXd E, Y;
  const Eigen::VectorXd X = s.model_input_zero_acceleration(0.0, s.initial_state(), {});
  const int n_eval = 2000;
  auto t0 = Clock::now();
  for (int i = 0; i < n_eval; ++i) ad::evaluate_double(model, sim::Simulator::representation(), X, E, Y);
  const double t_eval = std::chrono::duration<double>(Clock::now() - t0).count() / n_eval;

  // cost of one ad::jacobian over the solved accelerations (ceil(n / 8) AD passes)
  Eigen::MatrixXd dE, dY;
  const std::vector<int> columns = s.acceleration_indices();
  t0 = Clock::now();
  for (int i = 0; i < n_eval / 10; ++i) ad::jacobian(model, sim::Simulator::representation(), X, columns, dE, dY, &E);
  const double t_jac = std::chrono::duration<double>(Clock::now() - t0).count() / (n_eval / 10);

  nlohmann::json j;
  j["ad_jacobian_us"] = 1e6 * t_jac;
  j["ad_passes"] = (columns.size() + ad::kChunk - 1) / ad::kChunk;
  j["case"] = "uh60a";
  j["flight"] = "100 kt level flight, trimmed (hybrid-ad)";
  j["states"] = s.size();
  j["state_names"] = s.state_names();
  j["solved_accelerations"] = s.acceleration_indices().size();
  j["tolerance"] = tolerance;
  j["output_points"] = points;
  j["simulated_seconds"] = simulated;
  j["rotor_revolutions"] = simulated * s.initial_input()(model.layout().fd() + kPsi) / (2.0 * 3.14159265358979323846);
  j["repetitions"] = repetitions;
  j["double_evaluation_us"] = 1e6 * t_eval;
  j["hardware_threads"] = std::thread::hardware_concurrency();
  for (const auto method : {sim::RkMethod::kDormandPrince54, sim::RkMethod::kVerner65}) {
    // median over repetitions
    std::vector<sim::SimulationResult> results;
    std::vector<sim::SimulatorTimings> timings;
    for (int k = 0; k < repetitions; ++k) {
      s.reset_timings();
      results.push_back(s.simulate(simulated, tolerance, points, {}, method));
      timings.push_back(s.timings());
    }
    std::vector<int> order(repetitions);
    for (int k = 0; k < repetitions; ++k) order[k] = k;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return results[a].wall_seconds < results[b].wall_seconds; });
    const int m = order[repetitions / 2];
    const auto& r = results[m];
    const auto& tm = timings[m];
    const double wall = r.wall_seconds;
    const double model_eval = std::min(tm.ad_jacobian, tm.evaluations * t_eval);
    const double overhead = wall - tm.ad_jacobian - tm.linear_solve;
    nlohmann::json k;
    k["integrator"] = sim::to_string(method);
    k["wall_seconds"] = wall;
    k["real_time_factor"] = simulated / wall;  // median run
    k["real_time_factor_best"] = simulated / results[order.front()].wall_seconds;
    k["steps"] = r.stats.steps;
    k["rejected_steps"] = r.stats.rejected;
    k["rhs_evaluations"] = r.stats.rhs_evaluations;
    k["wall_per_rhs_us"] = 1e6 * wall / r.stats.rhs_evaluations;
    k["split_seconds"] = {{"model_evaluation", model_eval},
                          {"mass_matrix_ad", tm.ad_jacobian - model_eval},
                          {"linear_solve", tm.linear_solve},
                          {"integrator_overhead", overhead},
                          {"of_which_state_assembly", tm.assembly}};
    k["split_fraction"] = {{"model_evaluation", model_eval / wall},
                           {"mass_matrix_ad", (tm.ad_jacobian - model_eval) / wall},
                           {"linear_solve", tm.linear_solve / wall},
                           {"integrator_overhead", overhead / wall}};
    j["runs"].push_back(k);
  }
  std::cout << j.dump(2) << "\n";
  return 0;
}
