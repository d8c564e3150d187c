// Sensitivity benchmark: every derivative of the UH-60A 100 kt body8 eigenvalues with
// respect to 20 case parameters, by analysis::sensitivity (implicit function theorem, total
// derivatives along the trim tangent) and by central differences of whole re-trims and
// re-linearizations (the way engineers do it today, each re-trim warm-started from the nominal
// trim), in one run. Accuracy of both against a reference: Richardson-extrapolated differences of
// re-trims at steps h and h/2 with the trims converged to 1e-13. JSON to stdout;
// benchmarks/make_sensitivity_results.py writes SENSITIVITY_RESULTS.md.
#include "ad/second_order.h"
#include "analysis/sensitivity.h"
#include "io/case_parameter.h"
#include "core/heap_policy.h"
#include "io/model_from_case.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>

using namespace rotorad;

// Eigen's AutoDiffScalar nested in itself, for the scalar comparison below: it mixes with double in
// matrix expressions once this is declared (its derivatives' scalar is not double).
namespace Eigen {
template <typename Inner, int Rows, int Options, int MaxRows, typename BinaryOp>
struct ScalarBinaryOpTraits<AutoDiffScalar<Matrix<AutoDiffScalar<Inner>, Rows, 1, Options, MaxRows, 1>>, double,
                            BinaryOp> {
  using ReturnType = AutoDiffScalar<Matrix<AutoDiffScalar<Inner>, Rows, 1, Options, MaxRows, 1>>;
};
template <typename Inner, int Rows, int Options, int MaxRows, typename BinaryOp>
struct ScalarBinaryOpTraits<double, AutoDiffScalar<Matrix<AutoDiffScalar<Inner>, Rows, 1, Options, MaxRows, 1>>,
                            BinaryOp> {
  using ReturnType = AutoDiffScalar<Matrix<AutoDiffScalar<Inner>, Rows, 1, Options, MaxRows, 1>>;
};
}  // namespace Eigen

namespace {

using cd = std::complex<double>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A kernel of the model's kind (cross products, a 3x3 inverse, trigonometry, atan2, a square root,
// divisions) for the cost of one evaluation in each scalar type.
template <class T>
__attribute__((noinline)) T kernel(const Vec3<T>& a, const Vec3<T>& b, const Mat3<T>& M) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Vec3<T> c = a.cross(b);
  const Vec3<T> d = M * c + 2.0 * a;
  const T s = sin(d(0)) * cos(d(1)) + sqrt(d.squaredNorm() + 1.0) + atan2_t(d(2), d(0));
  const Vec3<T> e = M.inverse() * (d * s) - b.cross(c);
  return e.dot(a) + s * s / d(1);
}
// Nanoseconds per kernel call, best of 5 runs of 20000; seed: the input's first entry.
template <class T>
double kernel_ns(const T& seed) {
  Vec3<T> a, b;
  Mat3<T> M;
  for (int i = 0; i < 3; ++i) {
    a(i) = seed * (0.1 + i);
    b(i) = seed * (0.3 - i) + 1.0;
    for (int j = 0; j < 3; ++j) M(i, j) = seed * (0.01 * (i + j)) + (i == j ? 1.0 : 0.0);
  }
  double best = 1e30;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 20000; ++k) a(0) = a(0) + kernel(a, b, M) * 1e-12;
    best = std::min(best, seconds_since(t0));
  }
  return best / 20000 * 1e9;
}

const std::vector<std::string> kParameters{"environment.air_density",
                                           "rotor.omega",
                                           "rotor.first_offset",
                                           "rotor.blade.mass",
                                           "rotor.blade.cg[0]",
                                           "rotor.aero.twist_root",
                                           "rotor.aero.lift_slope",
                                           "rotor.aero.semichord",
                                           "rotor.aero.drag[0]",
                                           "rotor.aero.twist_slope",
                                           "rotor.springs.lag_damper.damping",
                                           "rotor.springs.lag_damper.stiffness",
                                           "fuselage.mass",
                                           "fuselage.inertia.iyy",
                                           "fuselage.inertia.ixx",
                                           "fuselage.cg.station",
                                           "fuselage.cg.waterline",
                                           "fuselage.shaft_tilt.pitch",
                                           "tail.surfaces[0].area",
                                           "tail.surfaces[2].area"};

Eigen::VectorXcd eigenvalues(const analysis::LinearModel& m) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(m.modes.size()));
  for (size_t i = 0; i < m.modes.size(); ++i) v(static_cast<Eigen::Index>(i)) = m.modes[i].eigenvalue;
  return v;
}

cd nearest(const Eigen::VectorXcd& v, cd z) {
  cd best = v(0);
  for (Eigen::Index i = 1; i < v.size(); ++i)
    if (std::abs(v(i) - z) < std::abs(best - z)) best = v(i);
  return best;
}

// d lambda/dp of every nominal eigenvalue by central differences of re-trims and re-linearizations
Eigen::VectorXcd differenced(const analysis::CaseParameter& p, double h, const analysis::LinearizeOptions& lo,
                             const Eigen::VectorXcd& nominal, const Eigen::VectorXd& start) {
  std::array<Eigen::VectorXcd, 2> l;
  for (int side = 0; side < 2; ++side) {
    const auto rc = p.rebuild(p.value + (side == 0 ? h : -h));
    analysis::LinearizeOptions o = lo;
    o.trim.initial_unknowns = start;
    const analysis::LinearModel m = analysis::linearize(rc.c, *rc.model, o);
    l[side] = eigenvalues(m);
  }
  Eigen::VectorXcd d(nominal.size());
  for (Eigen::Index i = 0; i < nominal.size(); ++i)
    d(i) = (nearest(l[0], nominal(i)) - nearest(l[1], nominal(i))) / (2.0 * h);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  rotorad::tune_heap_for_repeated_solves();  // as the CLI does (core/heap_policy.h)
  int repeats = 3;
  size_t count = kParameters.size();
  bool reference = true, differences = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--repeats=", 0) == 0) repeats = std::max(1, std::atoi(a.c_str() + 10));
    if (a.rfind("--parameters=", 0) == 0) count = std::clamp<size_t>(std::atoi(a.c_str() + 13), 1, kParameters.size());
    if (a == "--no-reference") reference = false;
    if (a == "--only-sensitivity") reference = differences = false;  // for a profile of the sensitivity part
  }
  const std::string name = "uh60a";
  const Case c = load_case(name);
  const auto shared = std::make_shared<const Model>(build_model(c));
  const Model& model = *shared;
  std::vector<analysis::CaseParameter> params;
  for (size_t k = 0; k < count; ++k) params.push_back(case_parameter(name, {}, kParameters[k], shared));
  analysis::SensitivityOptions so;
  so.linearize.trim.flight.speed_kt = 100.0;
  so.linearize.reduce = analysis::Reduction::kBody8;
  so.linearize.trim.tolerance = 1e-10;

  nlohmann::json out;
  out["case"] = name;
  out["speed_kt"] = 100.0;
  out["reduce"] = "body8";
  out["parameters"] = std::vector<std::string>(kParameters.begin(), kParameters.begin() + static_cast<long>(count));
  out["repeats"] = repeats;

  // ours (median of the repeats)
  analysis::SensitivityResult s;
  std::vector<double> t_ours;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    s = analysis::sensitivity(c, model, params, so);
    t_ours.push_back(seconds_since(t0));
  }
  std::sort(t_ours.begin(), t_ours.end());
  const auto& es = *s.eigenvalue_sensitivity;
  const Eigen::VectorXcd& nominal = es.decomposition.eigenvalues;
  const Eigen::VectorXd& V = s.trim.result.V;

  // central differences of re-trims and re-linearizations, relative step 1e-4 (median of repeats)
  std::vector<Eigen::VectorXcd> fd(count);
  std::vector<double> t_fd;
  for (int r = 0; r < (differences ? repeats : 0); ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    analysis::TrimSolution nominal_trim =
        analysis::trim(c, model, so.linearize.trim);  // the nominal trim, as FD needs it too
    for (size_t k = 0; k < count; ++k)
      fd[k] = differenced(params[k], 1e-4 * std::max(std::abs(params[k].value), 1e-300), so.linearize, nominal,
                          nominal_trim.result.V);
    t_fd.push_back(seconds_since(t0));
  }
  std::sort(t_fd.begin(), t_fd.end());
  out["sensitivity_seconds"] = t_ours[t_ours.size() / 2];
  if (differences) {
    out["differences_seconds"] = t_fd[t_fd.size() / 2];
    out["time_ratio"] = t_ours[t_ours.size() / 2] / t_fd[t_fd.size() / 2];
  }
  out["model_rebuilds"] = s.model_rebuilds;

  // Second-order AD (ad/second_order.h) against the differences along the trim's tangent, on the
  // seeded coefficients among the parameters: the same sensitivities with the coefficient
  // unmarked take the difference path. Time and agreement of dA/dp (body8), and the cost of one
  // linear model with t tangents against one without.
  if (ad::has_second_order() && differences) {
    std::vector<analysis::CaseParameter> exact, differenced_path;
    for (const auto& p : params)
      if (p.coefficient) {
        exact.push_back(p);
        differenced_path.push_back(p);
        differenced_path.back().coefficient.reset();
      }
    if (!exact.empty()) {
      analysis::SensitivityOptions lo = so;
      lo.of = analysis::SensitivityOf::kLinear;
      std::vector<double> t_ad, t_diff;
      analysis::SensitivityResult a, d;
      for (int r = 0; r < repeats; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        a = analysis::sensitivity(c, model, exact, lo);
        t_ad.push_back(seconds_since(t0));
        t0 = std::chrono::steady_clock::now();
        d = analysis::sensitivity(c, model, differenced_path, lo);
        t_diff.push_back(seconds_since(t0));
      }
      std::sort(t_ad.begin(), t_ad.end());
      std::sort(t_diff.begin(), t_diff.end());
      nlohmann::json so_json;
      so_json["parameters"] = exact.size();
      so_json["linear_ad_seconds"] = t_ad[t_ad.size() / 2];
      so_json["linear_difference_seconds"] = t_diff[t_diff.size() / 2];
      nlohmann::json agreement = nlohmann::json::array();
      for (size_t k = 0; k < exact.size(); ++k) {
        const Eigen::MatrixXd& A_ad = a.linear_sensitivity->A[k];
        const Eigen::MatrixXd& A_diff = d.linear_sensitivity->A[k];
        agreement.push_back(
            {{"parameter", exact[k].name},
             {"linear", a.parameters[k].linear},
             {"max_abs_dA_dp", A_ad.cwiseAbs().maxCoeff()},
             {"relative_difference", (A_ad - A_diff).cwiseAbs().maxCoeff() / A_ad.cwiseAbs().maxCoeff()}});
      }
      so_json["agreement"] = agreement;
      // one linear model (body8, averaged) with 0..kTangentDirections tangents along dV of the first parameter
      const Model evaluated = ad::seeded_copy(model, {*exact[0].coefficient});
      nlohmann::json per_tangents = nlohmann::json::array();
      for (int nt = 0; nt <= kTangentDirections; ++nt) {
        std::vector<double> t;
        for (int r = 0; r < repeats; ++r) {
          const auto t0 = std::chrono::steady_clock::now();
          if (nt == 0) {
            analysis::linearize_at(c, model, s.trim, so.linearize);
          } else {
            std::vector<linear::StateSpaceTangent> tangents;
            const Eigen::MatrixXd dV = s.trim_sensitivity.d_dp.leftCols(1).replicate(1, nt);
            analysis::linearize_at_with_tangents(c, model, s.trim, so.linearize, evaluated, dV, tangents);
          }
          t.push_back(seconds_since(t0));
        }
        std::sort(t.begin(), t.end());
        per_tangents.push_back({{"tangents", nt}, {"seconds", t[t.size() / 2]}});
      }
      so_json["linear_model_seconds"] = per_tangents;
      // one kernel evaluation: first order (AutoDiffN<8>), Eigen's AutoDiffScalar nested (8
      // Jacobian directions of AutoDiffN<4>) and the jet rotorad uses (the same numbers)
      using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<AutoDiffN<4>, 8, 1>>;
      Nested nested;
      nested.value() = AutoDiffN<4>(0.5, 4, 0);
      nested.derivatives().setConstant(AutoDiffN<4>(0.0, Eigen::Vector4d::Zero()));
      nested.derivatives()(0) = AutoDiffN<4>(1.0, Eigen::Vector4d::Zero());
      SecondOrderScalar jet(0.5);
      jet.t(0) = 1.0;
      jet.j(0) = 1.0;
      so_json["kernel_ns"] = {{"autodiff_8", kernel_ns(AutoDiffN<8>(0.5, 8, 0))},
                              {"eigen_nested_8x4", kernel_ns(nested)},
                              {"jet_8x4", kernel_ns(jet)}};
      out["second_order"] = so_json;
    }
  }

  if (reference) {
    analysis::LinearizeOptions tight = so.linearize;
    tight.trim.tolerance = 1e-13;
    nlohmann::json acc = nlohmann::json::array();
    for (size_t k = 0; k < count; ++k) {
      const double h = 1e-3 * std::abs(params[k].value);
      const Eigen::VectorXcd d1 = differenced(params[k], h, tight, nominal, V);
      const Eigen::VectorXcd d2 = differenced(params[k], h / 2.0, tight, nominal, V);
      const Eigen::VectorXcd ref = (4.0 * d2 - d1) / 3.0;
      double err_ours = 0.0, err_fd = 0.0, scale = 0.0;
      for (Eigen::Index i = 0; i < nominal.size(); ++i) {
        if (!es.decomposition.simple[static_cast<size_t>(i)]) continue;
        scale = std::max(scale, std::abs(ref(i)));
      }
      for (Eigen::Index i = 0; i < nominal.size(); ++i) {
        if (!es.decomposition.simple[static_cast<size_t>(i)]) continue;
        err_ours = std::max(err_ours, std::abs(es.d_dp(i, static_cast<Eigen::Index>(k)) - ref(i)) / scale);
        err_fd = std::max(err_fd, std::abs(fd[k](i) - ref(i)) / scale);
      }
      acc.push_back({{"parameter", params[k].name},
                     {"scale", scale},
                     {"error_sensitivity", err_ours},
                     {"error_differences", err_fd}});
    }
    out["accuracy"] = acc;
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
