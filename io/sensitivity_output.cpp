#include "io/sensitivity_output.h"

#include "core/case_error.h"
#include "io/atomic_file.h"
#include "io/linear_json.h"
#include "io/trim_json.h"

#include <cmath>
#include <filesystem>
#include <map>

namespace rotorad {

namespace {

// p dq/dp, the change of q per relative change of p (0 for p = 0, where it is not informative)
double per_log(double value, double d) { return value * d; }

nlohmann::json complex_json(std::complex<double> z) {
  if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) return nullptr;
  return {{"re", z.real()}, {"im", z.imag()}};
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::vector<std::string> parameter_names(const analysis::SensitivityResult& r) {
  std::vector<std::string> n;
  for (const auto& p : r.parameters) n.push_back(p.name);
  return n;
}

}  // namespace

nlohmann::json sensitivity_json(const analysis::SensitivityResult& r) {
  nlohmann::json j;
  j["case"] = r.trim.case_name;
  j["of"] = to_string(r.of);
  j["method"] =
      "implicit function theorem on the harmonic balance with its exact AD Jacobian; total derivatives along the "
      "trim's tangent; partial derivatives in each parameter at fixed state exact by AD where the model carries it "
      "(partials \"ad\"), else by fourth-order Richardson extrapolation of central differences of the rebuilt "
      "model (steps below)";
  j["trim"] = trim_json(r.trim);
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : r.parameters)
    params.push_back({{"name", p.name},
                      {"value", p.value},
                      {"step", p.step},
                      {"scheme", p.scheme},
                      {"partials", p.partials},
                      {"linear", p.linear}});
  j["parameters"] = params;
  const auto& ts = r.trim_sensitivity;
  const auto rows = [&](const std::vector<std::string>& names, const Eigen::VectorXd& values,
                        const Eigen::MatrixXd& d) {
    nlohmann::json a = nlohmann::json::array();
    for (size_t i = 0; i < names.size(); ++i) {
      nlohmann::json row{{"name", names[i]}, {"value", values(static_cast<Eigen::Index>(i))}};
      nlohmann::json dp = nlohmann::json::array(), dl = nlohmann::json::array();
      for (size_t k = 0; k < r.parameters.size(); ++k) {
        const double v = d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
        dp.push_back(finite_or_null(v));
        dl.push_back(finite_or_null(per_log(r.parameters[k].value, v)));
      }
      row["d_dp"] = dp;
      row["d_dlnp"] = dl;
      a.push_back(row);
    }
    return a;
  };
  j["trim_sensitivity"] = {{"unknowns", rows(ts.unknowns, ts.values, ts.d_dp)},
                           {"outputs", rows(ts.outputs, ts.output_values, ts.outputs_d_dp)}};
  if (r.linear) {  // the model; its derivatives with --of linear
    const linear::StateSpace& ss = r.linear->model;
    nlohmann::json lin = state_space_json(ss, r.linear->modes);
    if (r.linear_sensitivity) {
      nlohmann::json per = nlohmann::json::array();
      for (size_t k = 0; k < r.parameters.size(); ++k)
        per.push_back({{"parameter", r.parameters[k].name},
                       {"dA_dp", matrix_json(r.linear_sensitivity->A[k])},
                       {"dB_dp", matrix_json(r.linear_sensitivity->B[k])},
                       {"dC_dp", matrix_json(r.linear_sensitivity->C[k])},
                       {"dD_dp", matrix_json(r.linear_sensitivity->D[k])}});
      lin["derivatives"] = per;
    }
    j["linear"] = lin;
  }
  if (r.eigenvalue_sensitivity) {
    const auto& es = *r.eigenvalue_sensitivity;
    const auto& d = es.decomposition;
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < d.eigenvalues.size(); ++i) {
      const size_t si = static_cast<size_t>(i);
      nlohmann::json e{{"label", es.labels[si]},
                       {"re", d.eigenvalues(i).real()},
                       {"im", d.eigenvalues(i).imag()},
                       {"frequency", es.frequency(i)},
                       {"damping", es.damping(i)},
                       {"simple", static_cast<bool>(d.simple[si])},
                       {"condition", finite_or_null(d.condition(i))},
                       {"separation", finite_or_null(d.separation(i))}};
      if (d.semisimple[si]) {  // the group's derivatives (linear/eigenvalue_derivatives.h)
        e["semisimple_group"] = d.group[si];
        e["note"] = d.reason[si];
      } else if (!d.simple[si]) {
        e["refused"] = d.reason[si];
      }
      nlohmann::json dl = nlohmann::json::array(), dln = nlohmann::json::array(), df = nlohmann::json::array(),
                     dz = nlohmann::json::array();
      for (size_t k = 0; k < r.parameters.size(); ++k) {
        const Eigen::Index col = static_cast<Eigen::Index>(k);
        dl.push_back(complex_json(es.d_dp(i, col)));
        dln.push_back(complex_json(r.parameters[k].value * es.d_dp(i, col)));
        df.push_back(finite_or_null(es.frequency_d_dp(i, col)));
        dz.push_back(finite_or_null(es.damping_d_dp(i, col)));
      }
      e["d_dp"] = dl;
      e["d_dlnp"] = dln;
      e["frequency_d_dp"] = df;
      e["damping_d_dp"] = dz;
      a.push_back(e);
    }
    j["eigenvalues"] = a;
  }
  if (r.model_partials) {
    const auto& mp = *r.model_partials;
    j["model"] = {
        {"azimuth_deg", mp.azimuth_deg},
        {"representation", "rotating rotor DOF and blade outputs, nonrotating controls"},
        {"state", {{"names", mp.inputs}, {"values", std::vector<double>(mp.X.data(), mp.X.data() + mp.X.size())}}},
        {"equations", rows(mp.equations, mp.E, mp.dE_dp)},
        {"outputs", rows(mp.outputs, mp.Y, mp.dY_dp)}};
  }
  j["wall_seconds"] = r.wall_seconds;
  j["model_rebuilds"] = r.model_rebuilds;
  return j;
}

ExportSet sensitivity_export_set(const analysis::SensitivityResult& r) {
  ExportSet s;
  const size_t np = r.parameters.size();
  Eigen::MatrixXd pv(static_cast<Eigen::Index>(np), 2);
  for (size_t k = 0; k < np; ++k) pv.row(static_cast<Eigen::Index>(k)) << r.parameters[k].value, r.parameters[k].step;
  s.matrices.emplace_back("parameter_values", pv);
  const auto& ts = r.trim_sensitivity;
  s.matrices.emplace_back("unknown_values", Eigen::MatrixXd(ts.values));
  s.matrices.emplace_back("dV_dp", ts.d_dp);
  s.matrices.emplace_back("output_values", Eigen::MatrixXd(ts.output_values));
  s.matrices.emplace_back("doutputs_dp", ts.outputs_d_dp);
  s.name_lists.emplace_back("parameters", parameter_names(r));
  std::vector<std::string> schemes, partials, linear;
  for (const auto& p : r.parameters)
    schemes.push_back(p.scheme), partials.push_back(p.partials), linear.push_back(p.linear);
  s.name_lists.emplace_back("parameter_schemes", schemes);
  s.name_lists.emplace_back("parameter_partials", partials);
  if (r.linear) s.name_lists.emplace_back("parameter_linear", linear);
  s.name_lists.emplace_back("unknowns", ts.unknowns);
  s.name_lists.emplace_back("trim_outputs", ts.outputs);
  if (r.linear) {
    const linear::StateSpace& ss = r.linear->model;
    s.matrices.emplace_back("A", ss.A);
    s.matrices.emplace_back("B", ss.B);
    s.matrices.emplace_back("C", ss.C);
    s.matrices.emplace_back("D", ss.D);
    for (size_t k = 0; r.linear_sensitivity && k < np; ++k) {
      const std::string n = std::to_string(k + 1);
      s.matrices.emplace_back("dA_dp_" + n, r.linear_sensitivity->A[k]);
      s.matrices.emplace_back("dB_dp_" + n, r.linear_sensitivity->B[k]);
      s.matrices.emplace_back("dC_dp_" + n, r.linear_sensitivity->C[k]);
      s.matrices.emplace_back("dD_dp_" + n, r.linear_sensitivity->D[k]);
    }
    s.name_lists.emplace_back("states", signal_names(ss.states));
    s.name_lists.emplace_back("inputs", signal_names(ss.inputs));
    s.name_lists.emplace_back("outputs", signal_names(ss.outputs));
  }
  if (r.eigenvalue_sensitivity) {
    const auto& es = *r.eigenvalue_sensitivity;
    const Eigen::Index n = es.decomposition.eigenvalues.size();
    Eigen::MatrixXd ev(n, 5);
    for (Eigen::Index i = 0; i < n; ++i)
      ev.row(i) << es.decomposition.eigenvalues(i).real(), es.decomposition.eigenvalues(i).imag(), es.frequency(i),
          es.damping(i), es.decomposition.simple[static_cast<size_t>(i)] ? 1.0 : 0.0;
    s.matrices.emplace_back("eigenvalues", ev);
    s.matrices.emplace_back("dlambda_dp_re", Eigen::MatrixXd(es.d_dp.real()));
    s.matrices.emplace_back("dlambda_dp_im", Eigen::MatrixXd(es.d_dp.imag()));
    s.matrices.emplace_back("dfrequency_dp", es.frequency_d_dp);
    s.matrices.emplace_back("ddamping_dp", es.damping_d_dp);
    s.name_lists.emplace_back("modes", es.labels);
  }
  if (r.model_partials) {
    const auto& mp = *r.model_partials;
    s.matrices.emplace_back("model_state", Eigen::MatrixXd(mp.X));
    s.matrices.emplace_back("E", Eigen::MatrixXd(mp.E));
    s.matrices.emplace_back("Y", Eigen::MatrixXd(mp.Y));
    s.matrices.emplace_back("dE_dp", mp.dE_dp);
    s.matrices.emplace_back("dY_dp", mp.dY_dp);
    s.name_lists.emplace_back("model_inputs", mp.inputs);
    s.name_lists.emplace_back("equations", mp.equations);
    s.name_lists.emplace_back("model_outputs", mp.outputs);
  }
  s.strings.emplace_back("case_name", r.trim.case_name);
  s.strings.emplace_back("of", to_string(r.of));
  return s;
}

void write_sensitivity_output(const std::string& path, const analysis::SensitivityResult& r) {
  const std::string ext = result_extension(path, {".json", ".mat", ".csv"});
  try {
    if (ext == ".json") {
      write_file_atomically(path, sensitivity_json(r).dump(2) + "\n");
    } else if (ext == ".mat") {
      write_mat(path, sensitivity_export_set(r));
    } else if (ext == ".csv") {
      std::map<std::string, std::string> rows{{"dV_dp", "unknowns"},
                                              {"doutputs_dp", "trim_outputs"},
                                              {"unknown_values", "unknowns"},
                                              {"output_values", "trim_outputs"},
                                              {"parameter_values", "parameters"}};
      std::map<std::string, std::string> cols{{"dV_dp", "parameters"}, {"doutputs_dp", "parameters"}};
      if (r.eigenvalue_sensitivity)
        for (const char* m : {"dlambda_dp_re", "dlambda_dp_im", "dfrequency_dp", "ddamping_dp"})
          rows[m] = "modes", cols[m] = "parameters";
      if (r.model_partials) {
        rows["dE_dp"] = "equations", cols["dE_dp"] = "parameters";
        rows["dY_dp"] = "model_outputs", cols["dY_dp"] = "parameters";
        rows["E"] = "equations", rows["Y"] = "model_outputs", rows["model_state"] = "model_inputs";
      }
      if (r.linear_sensitivity)
        for (size_t k = 0; k < r.parameters.size(); ++k) {
          const std::string n = std::to_string(k + 1);
          rows["dA_dp_" + n] = "states", cols["dA_dp_" + n] = "states";
          rows["dB_dp_" + n] = "states", cols["dB_dp_" + n] = "inputs";
          rows["dC_dp_" + n] = "outputs", cols["dC_dp_" + n] = "states";
          rows["dD_dp_" + n] = "outputs", cols["dD_dp_" + n] = "inputs";
        }
      write_csv(path, sensitivity_export_set(r), rows, cols);
    } else {
      throw CaseError(path, "--out", "unknown extension \"" + ext + "\"; expected .json, .mat or .csv");
    }
  } catch (const CaseError&) {
    throw;
  } catch (const std::exception& e) {
    throw CaseError(path, "--out", e.what());
  }
}

}  // namespace rotorad
