// Real-time factor of the time integration (sim/integrator.h, sim/cvode_integrator.h) for two
// UH-60A models trimmed at 100 kt and integrated without input:
//
//   flap-lag          the case's [integration] selection (flap and lag of every blade, fuselage,
//                     three-state inflow), started from the case's flap-lag trim;
//   flap-lag-torsion  the same with torsion added to the rotor DOF of both the trim and the
//                     integration selection (started from a trim that includes torsion). The
//                     built-in case has no torsion restraint and no torsion inertia (blade
//                     inertia (0, 573.42, 573.42), a lag-damper-only spring model), so that
//                     torsion is singular there (checked and reported: "torsion_as_is"); this
//                     model adds notional torsion properties (see kTorsion* below).
//
// Integrators: Dormand-Prince 5(4), Verner 6(5) (the seed's DVERK) and SUNDIALS CVODE BDF (dense
// Newton, difference-quotient Jacobian), each at the given tolerances (TOLINT, relative and
// absolute). Prints JSON: the real-time factor (simulated seconds per wall second; median and
// best of the repetitions), step counts, the error of the final state against Dormand-Prince at
// 1e-10 (max_i |z_i - z_ref,i| / (1 + |z_ref,i|)), and the split of the wall time between model evaluation, the
// mass-matrix AD, the linear solve and the integrator.
//
// Each z' costs what Simulator::derivative does for the mass matrix (AD passes of 8 over the
// solved accelerations, every pass after the first evaluated at a unit acceleration of one more
// column, which E's affinity turns into that column; see sim/integrator.cpp). "model_evaluation"
// is the share one double evaluation of E per z' would cost (measured separately),
// "mass_matrix_ad" the rest of that time, "integrator" the wall time outside z''s AD and linear
// solve (state assembly, the integrator's own arithmetic, and for CVODE its Newton iterations
// and the LU of its n x n iteration matrix). "costs_us" compares, interleaved, derivative()'s
// mass matrix with the previous scheme (passes of 8 plus up to three double evaluations), passes
// of 16 (ad::jacobian_with_chunk) plus double evaluations, and passes of 8 only.
//
//   bench_simulation [seconds] [tolerances, comma-separated] [repetitions]
#include "ad/jacobian.h"
#include "core/springs.h"
#include "io/case_file.h"
#include "core/heap_policy.h"
#include "io/model_from_case.h"
#include "sim/cvode_integrator.h"
#include "sim/ida_integrator.h"
#include "sim/implicit_form.h"
#include "sim/integrator.h"
#include "trim/harmonic_balance.h"
#include "trim/trim_run.h"

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

using namespace rotorad;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double kPi = 3.14159265358979323846;

// Notional torsion properties of the flap-lag-torsion model (not in the seed's Table 10): a
// torsion inertia of the blade about its c.g. of 1.5 slug ft^2 (8 slug with a radius of gyration
// of a quarter chord), a torsion spring at the second hinge giving a nonrotating torsion
// frequency of 4.3 Omega (the UH-60A's first torsion mode is near 4.4/rev), 2 % critical damping,
// and the torsion axis at the quarter chord (Theodorsen's a = -0.5; at the case's midchord axis
// the lift moment would bring this spring close to divergence).
constexpr double kTorsionInertia = 1.5;
constexpr double kTorsionFrequencyPerRev = 4.3;
constexpr double kTorsionDampingRatio = 0.02;
constexpr double kTorsionAxis = -0.5;

// The case's lag damper plus a linear torsion spring and damper.
struct LagDamperAndTorsionSpring {
  LinearLagDamper lag;
  double torsion_stiffness = 0.0, torsion_damping = 0.0;
  template <typename T>
  Vec3<T> operator()(const HingeState<T>& s) const {
    Vec3<T> q = lag(s);
    q(2) = -torsion_stiffness * s.angle(2) - torsion_damping * s.rate(2);
    return q;
  }
};

struct ModelCase {
  std::string name;
  std::unique_ptr<Model> model;
  Selection trim_selection, integration_selection;
  TrimSettings trim;
  nlohmann::json description;
};

void add_torsion(Selection& s) {
  if (std::find(s.rotor_dofs.begin(), s.rotor_dofs.end(), kTorsion) == s.rotor_dofs.end())
    s.rotor_dofs.push_back(kTorsion);
}

nlohmann::json stats_json(const sim::RkStats& s) {
  return {{"steps", s.steps}, {"rejected_steps", s.rejected}, {"rhs_evaluations", s.rhs_evaluations}};
}

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::atof(item.c_str()));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  rotorad::tune_heap_for_repeated_solves();  // as the CLI does (core/heap_policy.h)
  const double simulated = argc > 1 ? std::atof(argv[1]) : 2.0;
  const Case c = load_case("uh60a");
  const std::vector<double> tolerances = argc > 2 ? parse_list(argv[2]) : std::vector<double>{c.integration.tolerance};
  const int repetitions = std::max(1, argc > 3 ? std::atoi(argv[3]) : 3);
  trim::FlightCondition flight;
  flight.speed = 100.0 * 1.6878098571;
  const Representation rep = sim::Simulator::representation();
  const double omega = c.helicopter.rotor.omega;

  nlohmann::json j;
  j["case"] = "uh60a";
  j["flight"] = "100 kt level flight, trimmed (hybrid-ad)";
  j["simulated_seconds"] = simulated;
  j["tolerances"] = tolerances;
  j["repetitions"] = repetitions;
  j["hardware_threads"] = std::thread::hardware_concurrency();

  // ---- the case as it is, with torsion selected: is torsion meaningful there?
  {
    Case ct = c;
    add_torsion(ct.trim.selection);
    add_torsion(ct.integration.selection);
    const Model model = build_model(ct);
    const auto& r = ct.helicopter.rotor;
    nlohmann::json t;
    t["torsion_inertia"] = r.blade_inertia(0, 0);
    t["torsion_stiffness"] = r.springs.type == SpringType::kUser ? 0.0 : r.springs.stiffness(0);
    t["spring_model"] = model.spring_model().name();
    // the mass matrix of the selected equations at the flap-lag trim (torsion zero)
    Case cf = c;
    const Model mf = build_model(cf);
    const trim::HarmonicBalance hbf(mf, cf.trim, flight);
    const trim::TrimRun runf = trim::run_trim(hbf, {});
    // the simulator refuses the singular selection, naming the DOF without inertia: record that
    try {
      const sim::Simulator s(model, ct.integration.selection, hbf.state_at(runf.result.V, 0.0));
      const Eigen::VectorXd X = s.model_input_zero_acceleration(0.0, s.initial_state(), {});
      Eigen::MatrixXd dE, dY;
      ad::jacobian(model, rep, X, s.acceleration_indices(), dE, dY);
      Eigen::MatrixXd M(s.equations().size(), dE.cols());
      for (size_t k = 0; k < s.equations().size(); ++k) M.row(k) = dE.row(s.equations()[k]);
      const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues();
      t["mass_matrix_size"] = M.rows();
      t["mass_matrix_singular_value_ratio"] = sv(sv.size() - 1) / sv(0);
    } catch (const linear::SingularMassMatrix& e) {
      t["simulator_refuses"] = e.what();
    }
    const trim::HarmonicBalance hb(model, ct.trim, flight);
    const trim::TrimRun run = trim::run_trim(hb, {});
    t["trim_converged"] = run.converged();
    t["trim_message"] = run.result.message;
    j["torsion_as_is"] = t;
  }

  // ---- the two models
  std::vector<ModelCase> cases;
  {
    ModelCase m;
    m.name = "flap-lag";
    m.model = std::make_unique<Model>(build_model(c));
    m.trim = c.trim;
    m.integration_selection = c.integration.selection;
    m.description = {{"rotor_dofs", "flap, lag"}};
    cases.push_back(std::move(m));
  }
  {
    Case ct = c;
    add_torsion(ct.trim.selection);
    add_torsion(ct.integration.selection);
    ct.helicopter.rotor.blade_inertia(0, 0) = kTorsionInertia;
    ct.helicopter.rotor.aero.torsion_axis = kTorsionAxis;
    ModelCase m;
    m.name = "flap-lag-torsion";
    m.model = std::make_unique<Model>(build_model(ct));
    LagDamperAndTorsionSpring spring;
    const auto& sp = ct.helicopter.rotor.springs;
    spring.lag.stiffness = sp.lag_damper_stiffness;
    spring.lag.damping = sp.lag_damper_damping;
    spring.lag.arm = sp.lag_damper_arm;
    spring.lag.zero_angle = sp.lag_damper_zero_angle;
    const double w = kTorsionFrequencyPerRev * omega;
    spring.torsion_stiffness = kTorsionInertia * w * w;
    spring.torsion_damping = 2.0 * kTorsionDampingRatio * kTorsionInertia * w;
    m.model->set_spring_model(
        std::make_shared<SpringModelAdapter<LagDamperAndTorsionSpring>>(spring, "linear-lag-damper+torsion"));
    m.trim = ct.trim;
    m.integration_selection = ct.integration.selection;
    m.description = {{"rotor_dofs", "flap, lag, torsion"},
                     {"torsion_inertia", kTorsionInertia},
                     {"torsion_stiffness", spring.torsion_stiffness},
                     {"torsion_damping", spring.torsion_damping},
                     {"torsion_frequency_nonrotating_per_rev", kTorsionFrequencyPerRev},
                     {"torsion_axis", kTorsionAxis}};
    cases.push_back(std::move(m));
  }

  for (const ModelCase& mc : cases) {
    const Model& model = *mc.model;
    const trim::HarmonicBalance hb(model, mc.trim, flight);
    const trim::TrimRun run = trim::run_trim(hb, {});
    if (!run.converged()) {
      std::cerr << "bench_simulation: the 100 kt trim of the " << mc.name << " model did not converge\n";
      return 1;
    }
    const sim::Simulator s(model, mc.integration_selection, hb.state_at(run.result.V, 0.0));
    const int points =
        std::max(2, static_cast<int>(simulated / c.integration.final_time * c.integration.output_points));
    const std::vector<double> grid = sim::output_grid(0.0, simulated, points);
    const Eigen::VectorXd z0 = s.initial_state();
    const Eigen::VectorXd zero_u = Eigen::VectorXd::Zero(s.inputs());
    const sim::OdeRhs f = [&](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
      s.derivative(t, z, zero_u, dz);
    };

    nlohmann::json mj = mc.description;
    mj["model"] = mc.name;
    mj["states"] = s.size();
    mj["state_names"] = s.state_names();
    mj["solved_accelerations"] = s.acceleration_indices().size();
    mj["output_points"] = points;
    mj["rotor_revolutions"] = simulated * s.initial_input()(model.layout().fd() + kPsi) / (2.0 * kPi);
    mj["trim_residual"] = run.result.residual_norm;

    // cost of one double evaluation of E, one AD pass of each width, and of ways of getting the
    // mass matrix over the solved accelerations (interleaved, median of 15 x 100 calls each)
    const Eigen::VectorXd X = s.model_input_zero_acceleration(0.0, z0, {});
    const std::vector<int> columns = s.acceleration_indices();
    const int n_cols = static_cast<int>(columns.size());
    Eigen::VectorXd E, Y, E1, Y1, dz;
    Eigen::MatrixXd dE, dY;
    auto doubles = [&](int from) {  // columns[from..] as E(e_k) - E(0), one double evaluation each
      Eigen::VectorXd Xk = X;
      for (int k = from; k < n_cols; ++k) {
        Xk(columns[k]) = 1.0;
        ad::evaluate_double(model, rep, Xk, E1, Y1);
        Xk(columns[k]) = 0.0;
      }
    };
    const int prev_left = n_cols % 8 <= 3 && n_cols > 8 ? n_cols % 8 : 0;  // the earlier scheme: passes of 8
    const int w16_left = n_cols % 16 <= 3 && n_cols > 16 ? n_cols % 16 : 0;
    const std::vector<int> prev_cols(columns.begin(), columns.end() - prev_left);
    const std::vector<int> w16_cols(columns.begin(), columns.end() - w16_left);
    const std::vector<int> cols8(columns.begin(), columns.begin() + std::min(8, n_cols));
    const std::vector<int> cols16(columns.begin(), columns.begin() + std::min(16, n_cols));
    struct Scheme {
      std::string name;
      std::function<void()> run;
      std::vector<double> us;
    };
    std::vector<Scheme> schemes = {
        {"double_evaluation", [&] { ad::evaluate_double(model, rep, X, E, Y); }, {}},
        {"ad_pass_8", [&] { ad::jacobian_with_chunk(8, model, rep, X, cols8, dE, dY); }, {}},
        {"ad_pass_16", [&] { ad::jacobian_with_chunk(16, model, rep, X, cols16, dE, dY); }, {}},
        {"derivative", [&] { s.derivative(0.0, z0, zero_u, dz); }, {}},
        {"derivative_dense",  // the same with every acceleration its own AD direction
         [&] {
           const bool compressed = s.mass_matrix_compressed();
           s.use_mass_matrix_compression(false);
           s.derivative(0.0, z0, zero_u, dz);
           s.use_mass_matrix_compression(compressed);
         },
         {}},
        {"previous_passes_of_8_and_doubles",
         [&] {
           ad::jacobian_with_chunk(8, model, rep, X, prev_cols, dE, dY, &E, &Y);
           doubles(n_cols - prev_left);
         },
         {}},
        {"passes_of_16_and_doubles",
         [&] {
           ad::jacobian_with_chunk(16, model, rep, X, w16_cols, dE, dY);  // E, Y come with the pass
           doubles(n_cols - w16_left);
         },
         {}},
        {"passes_of_8_only", [&] { ad::jacobian_with_chunk(8, model, rep, X, columns, dE, dY, &E, &Y); }, {}},
    };
    sim::SimulatorTimings derivative_timings;
    for (int r = 0; r < 15; ++r)
      for (Scheme& sc : schemes) {
        s.reset_timings();
        const auto t0 = Clock::now();
        for (int i = 0; i < 100; ++i) sc.run();
        sc.us.push_back(1e6 * seconds_since(t0) / 100);
        if (sc.name == "derivative") {
          derivative_timings.ad_jacobian += s.timings().ad_jacobian;
          derivative_timings.linear_solve += s.timings().linear_solve;
          derivative_timings.evaluations += s.timings().evaluations;
        }
      }
    nlohmann::json costs;
    for (Scheme& sc : schemes) {
      std::sort(sc.us.begin(), sc.us.end());
      costs[sc.name] = sc.us[sc.us.size() / 2];
    }
    costs["derivative_mass_matrix"] = 1e6 * derivative_timings.ad_jacobian / derivative_timings.evaluations;
    costs["derivative_linear_solve"] = 1e6 * derivative_timings.linear_solve / derivative_timings.evaluations;
    const double t_eval = 1e-6 * costs["double_evaluation"].get<double>();
    mj["costs_us"] = costs;
    mj["previous_scheme"] = {
        {"ad_passes", (prev_cols.size() + 7) / 8}, {"width", 8}, {"double_evaluations", prev_left}};
    mj["width_16_scheme"] = {
        {"ad_passes", (w16_cols.size() + 15) / 16}, {"width", 16}, {"double_evaluations", w16_left}};
    {
      // derivative()'s plan (sim::mass_matrix_plan): q passes of its width w cover (w + 1) q - 1 columns
      // over the symmetric compression's directions when the simulator uses it
      const sim::MassMatrixPlan plan = sim::mass_matrix_plan(s.mass_matrix_directions());
      mj["derivative_scheme"] = {{"ad_passes", plan.passes},
                                 {"width", plan.width},
                                 {"double_evaluations", plan.double_evaluations},
                                 {"compressed", s.mass_matrix_compressed()},
                                 {"directions", s.mass_matrix_directions()}};
      const sim::MassMatrixPlan dense = sim::mass_matrix_plan(n_cols);
      mj["dense_scheme"] = {{"ad_passes", dense.passes},
                            {"width", dense.width},
                            {"double_evaluations", dense.double_evaluations},
                            {"directions", n_cols}};
    }

    // reference final state: Dormand-Prince at a tight tolerance
    sim::RkOptions ref_opt;
    ref_opt.rtol = ref_opt.atol = 1e-10;
    const sim::OdeSolution ref = sim::integrate(f, 0.0, z0, grid, ref_opt);
    mj["reference"] = {{"integrator", "dopri54"}, {"tolerance", ref_opt.rtol}, {"stats", stats_json(ref.stats)}};
    const Eigen::VectorXd z_trim = s.state_of(hb.state_at(run.result.V, s.azimuth(simulated, ref.z.back())));
    mj["final_drift_from_trim"] = ((ref.z.back() - z_trim).array().abs() / (1.0 + z_trim.array().abs())).maxCoeff();

    for (const double tolerance : tolerances) {
      for (const std::string integrator : {"dopri54", "verner65", "cvode-bdf", "ida-bdf"}) {
        sim::RkOptions opt;
        opt.rtol = opt.atol = tolerance;
        opt.method = integrator == "verner65" ? sim::RkMethod::kVerner65 : sim::RkMethod::kDormandPrince54;
        std::vector<double> wall;
        std::vector<sim::SimulatorTimings> timings;
        std::vector<double> residual_time;  // IDA's residual evaluations per repetition
        std::vector<sim::OdeSolution> sols;
        std::string error;
        // IDA on the implicit form: the residual is one double model evaluation (counted as
        // "model"), the iteration matrix one AD Jacobian (counted as "mass matrix"), IDA's own
        // Newton iterations and LU as "integrator"
        const sim::ImplicitForm implicit(s);
        const Eigen::VectorXd no_input = Eigen::VectorXd::Zero(s.inputs());
        double residual_seconds = 0.0, jacobian_seconds = 0.0;
        long residuals = 0;
        const sim::DaeResidual F = [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                       Eigen::VectorXd& r) {
          const auto t1 = Clock::now();
          implicit.residual(t, y, yp, no_input, r);
          residual_seconds += seconds_since(t1);
          ++residuals;
        };
        const sim::DaeJacobian Jf = [&](double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                        Eigen::MatrixXd& J) {
          const auto t1 = Clock::now();
          implicit.jacobian(t, cj, y, yp, no_input, J);
          jacobian_seconds += seconds_since(t1);
        };
        for (int k = 0; k < repetitions && error.empty(); ++k) {
          s.reset_timings();
          residual_seconds = jacobian_seconds = 0.0;
          residuals = 0;
          try {
            const auto t0 = Clock::now();
            if (integrator == "ida-bdf") {
              sols.push_back(sim::ida_bdf(F, 0.0, z0, implicit.consistent_rates(0.0, z0, no_input), grid, opt, &Jf));
            } else {
              sols.push_back(integrator == "cvode-bdf" ? sim::cvode_bdf(f, 0.0, z0, grid, opt)
                                                       : sim::integrate(f, 0.0, z0, grid, opt));
            }
            wall.push_back(seconds_since(t0));
            sim::SimulatorTimings tm = s.timings();
            if (integrator == "ida-bdf") {  // in the simulator's terms (see above)
              tm.evaluations = residuals;
              tm.ad_jacobian = residual_seconds + jacobian_seconds;
              tm.linear_solve = 0.0;
            }
            timings.push_back(tm);
            residual_time.push_back(residual_seconds);
          } catch (const std::exception& e) {
            error = e.what();
          }
        }
        nlohmann::json k;
        k["integrator"] = integrator;
        k["tolerance"] = tolerance;
        if (!error.empty()) {
          k["error"] = error;
          mj["runs"].push_back(k);
          continue;
        }
        std::vector<int> order(wall.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
        std::sort(order.begin(), order.end(), [&](int a, int b) { return wall[a] < wall[b]; });
        const int m = order[order.size() / 2];
        const auto& tm = timings[m];
        const double w = wall[m];
        const double model_eval =
            integrator == "ida-bdf" ? residual_time[m] : std::min(tm.ad_jacobian, tm.evaluations * t_eval);
        const double overhead = w - tm.ad_jacobian - tm.linear_solve;
        k["wall_seconds"] = w;
        k["real_time_factor"] = simulated / w;  // median run
        k["real_time_factor_best"] = simulated / wall[order.front()];
        k["stats"] = stats_json(sols[m].stats);
        k["derivatives"] = tm.evaluations;
        k["wall_per_derivative_us"] = 1e6 * w / tm.evaluations;
        Eigen::Index worst = 0;
        k["final_state_error"] =
            ((sols[m].z.back() - ref.z.back()).array().abs() / (1.0 + ref.z.back().array().abs())).maxCoeff(&worst);
        k["final_state_error_state"] = s.state_names()[worst];
        k["split_seconds"] = {{"model_evaluation", model_eval},
                              {"mass_matrix_ad", tm.ad_jacobian - model_eval},
                              {"linear_solve", tm.linear_solve},
                              {"integrator_overhead", overhead},
                              {"of_which_state_assembly", tm.assembly}};
        k["split_fraction"] = {{"model_evaluation", model_eval / w},
                               {"mass_matrix_ad", (tm.ad_jacobian - model_eval) / w},
                               {"linear_solve", tm.linear_solve / w},
                               {"integrator_overhead", overhead / w}};
        mj["runs"].push_back(k);
      }
    }
    j["models"].push_back(mj);
  }
  std::cout << j.dump(2) << "\n";
  return 0;
}
