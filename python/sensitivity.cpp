// rotorad.sensitivity (analysis/sensitivity.h): derivatives of the trim, the linear model and its
// eigenvalues with respect to case keys, as numpy arrays (columns: the parameters, in order).
#include "bindings.h"

#include "analysis/sensitivity.h"
#include "io/case_parameter.h"
#include "io/sensitivity_output.h"

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace rotorad::python {

namespace {

struct PySensitivity {
  analysis::SensitivityResult r;
  std::shared_ptr<const Model> model;
};

PySensitivity sensitivity(const py::object& case_, const std::vector<std::string>& parameters,
                          const py::kwargs& kwargs) {
  const PyCase& c = the_case(case_);
  Kwargs kw(kwargs);
  analysis::SensitivityOptions o;
  if (auto s = kw.text("of")) o.of = from_name<analysis::SensitivityOf>(*s);
  if (auto v = kw.number("relative_step")) o.relative_step = *v;
  o.linearize = take_linearize_options(kw);
  kw.finish();
  try {
    py::gil_scoped_release release;
    std::vector<analysis::CaseParameter> params;
    for (const auto& name : parameters) params.push_back(case_parameter(c.name_or_path, c.overrides, name, c.model));
    return PySensitivity{analysis::sensitivity(*c.c, *c.model, params, o), c.model};
  } catch (const analysis::TrimNotConverged& e) {
    raise_trim_not_converged(e, c.model);
  }
}

template <class Get>
py::list matrices(const PySensitivity& s, Get get) {
  py::list l;
  if (s.r.linear_sensitivity)
    for (const auto& m : get(*s.r.linear_sensitivity)) l.append(py::cast(Eigen::MatrixXd(m)));
  return l;
}

}  // namespace

void bind_sensitivity(py::module_& m) {
  py::class_<PySensitivity> cls(m, "Sensitivity",
                                "derivatives with respect to case parameters: rotorad.sensitivity's result; matrix "
                                "columns are the parameters in the order given");
  cls.def_property_readonly("of", [](const PySensitivity& s) { return std::string(to_string(s.r.of)); })
      .def_property_readonly("parameters",
                             [](const PySensitivity& s) {
                               std::vector<std::string> n;
                               for (const auto& p : s.r.parameters) n.push_back(p.name);
                               return n;
                             })
      .def_property_readonly(
          "values",
          [](const PySensitivity& s) {
            Eigen::VectorXd v(static_cast<Eigen::Index>(s.r.parameters.size()));
            for (size_t k = 0; k < s.r.parameters.size(); ++k)
              v(static_cast<Eigen::Index>(k)) = s.r.parameters[k].value;
            return v;
          },
          "the parameters' values, in the case's units")
      .def_property_readonly("steps",
                             [](const PySensitivity& s) {
                               Eigen::VectorXd v(static_cast<Eigen::Index>(s.r.parameters.size()));
                               for (size_t k = 0; k < s.r.parameters.size(); ++k)
                                 v(static_cast<Eigen::Index>(k)) = s.r.parameters[k].step;
                               return v;
                             })
      .def_property_readonly(
          "schemes",
          [](const PySensitivity& s) {
            std::vector<std::string> n;
            for (const auto& p : s.r.parameters) n.push_back(p.scheme);
            return n;
          },
          "central, or forward/backward for a parameter at a bound of its range")
      .def_property_readonly(
          "partials",
          [](const PySensitivity& s) {
            std::vector<std::string> n;
            for (const auto& p : s.r.parameters) n.push_back(p.partials);
            return n;
          },
          "ad where the partials at the held state are exact (the model carries the parameter), else difference")
      .def_property_readonly(
          "linear_derivatives",
          [](const PySensitivity& s) {
            std::vector<std::string> n;
            for (const auto& p : s.r.parameters) n.push_back(p.linear);
            return n;
          },
          "per parameter, for of=linear (dA/dp, ...) or eigenvalues (dlambda/dp): ad where exact by second-order AD, "
          "else difference (in p, by the scheme); empty for other quantities")
      .def_property_readonly("trim",
                             [](const PySensitivity& s) {
                               return PyTrim{s.r.trim, s.model};
                             })
      .def_property_readonly("linear",
                             [](const PySensitivity& s) -> py::object {
                               if (!s.r.linear) return py::none();
                               return py::cast(PyLinear{*s.r.linear, s.model});
                             })
      .def_property_readonly("unknowns", [](const PySensitivity& s) { return s.r.trim_sensitivity.unknowns; })
      .def_property_readonly(
          "dV_dp", [](const PySensitivity& s) { return Eigen::MatrixXd(s.r.trim_sensitivity.d_dp); },
          "d(trim unknowns)/dp")
      .def_property_readonly("outputs", [](const PySensitivity& s) { return s.r.trim_sensitivity.outputs; })
      .def_property_readonly("output_values",
                             [](const PySensitivity& s) { return Eigen::VectorXd(s.r.trim_sensitivity.output_values); })
      .def_property_readonly(
          "doutputs_dp", [](const PySensitivity& s) { return Eigen::MatrixXd(s.r.trim_sensitivity.outputs_d_dp); },
          "d(reported trim outputs)/dp: sticks (percent), attitude (deg), power, thrust, inflow")
      .def_property_readonly(
          "dA_dp", [](const PySensitivity& s) { return matrices(s, [](const auto& l) { return l.A; }); },
          "of=linear: dA/dp per parameter (empty otherwise)")
      .def_property_readonly(
          "dB_dp", [](const PySensitivity& s) { return matrices(s, [](const auto& l) { return l.B; }); },
          "of=linear: dB/dp per parameter (empty otherwise)")
      .def_property_readonly(
          "dC_dp", [](const PySensitivity& s) { return matrices(s, [](const auto& l) { return l.C; }); },
          "of=linear: dC/dp per parameter (empty otherwise)")
      .def_property_readonly(
          "dD_dp", [](const PySensitivity& s) { return matrices(s, [](const auto& l) { return l.D; }); },
          "of=linear: dD/dp per parameter (empty otherwise)")
      .def_property_readonly(
          "eigenvalues",
          [](const PySensitivity& s) -> py::object {
            if (!s.r.eigenvalue_sensitivity) return py::none();
            return py::cast(Eigen::VectorXcd(s.r.eigenvalue_sensitivity->decomposition.eigenvalues));
          },
          "sorted by frequency (as LinearModel.modes)")
      .def_property_readonly("labels",
                             [](const PySensitivity& s) -> py::object {
                               if (!s.r.eigenvalue_sensitivity) return py::none();
                               return py::cast(s.r.eigenvalue_sensitivity->labels);
                             })
      .def_property_readonly(
          "simple",
          [](const PySensitivity& s) -> py::object {
            if (!s.r.eigenvalue_sensitivity) return py::none();
            const auto& v = s.r.eigenvalue_sensitivity->decomposition.simple;
            return py::cast(std::vector<bool>(v.begin(), v.end()));
          },
          "False where an eigenvalue is repeated or defective: its derivatives are NaN")
      .def_property_readonly("dlambda_dp",
                             [](const PySensitivity& s) -> py::object {
                               if (!s.r.eigenvalue_sensitivity) return py::none();
                               return py::cast(Eigen::MatrixXcd(s.r.eigenvalue_sensitivity->d_dp));
                             })
      .def_property_readonly("dfrequency_dp",
                             [](const PySensitivity& s) -> py::object {
                               if (!s.r.eigenvalue_sensitivity) return py::none();
                               return py::cast(Eigen::MatrixXd(s.r.eigenvalue_sensitivity->frequency_d_dp));
                             })
      .def_property_readonly(
          "ddamping_dp",
          [](const PySensitivity& s) -> py::object {
            if (!s.r.eigenvalue_sensitivity) return py::none();
            return py::cast(Eigen::MatrixXd(s.r.eigenvalue_sensitivity->damping_d_dp));
          },
          "d(damping ratio)/dp")
      .def_property_readonly(
          "dE_dp",
          [](const PySensitivity& s) -> py::object {
            if (!s.r.model_partials) return py::none();
            return py::cast(Eigen::MatrixXd(s.r.model_partials->dE_dp));
          },
          "of=\"model\": the model's dE/dp at the trim state (rows: equation_names), X held")
      .def_property_readonly(
          "dY_dp",
          [](const PySensitivity& s) -> py::object {
            if (!s.r.model_partials) return py::none();
            return py::cast(Eigen::MatrixXd(s.r.model_partials->dY_dp));
          },
          "of=\"model\": dY/dp at the trim state (rows: output_names)")
      .def_property_readonly("equation_names",
                             [](const PySensitivity& s) -> py::object {
                               if (!s.r.model_partials) return py::none();
                               return py::cast(s.r.model_partials->equations);
                             })
      .def_property_readonly("output_names",
                             [](const PySensitivity& s) -> py::object {
                               if (!s.r.model_partials) return py::none();
                               return py::cast(s.r.model_partials->outputs);
                             })
      .def_property_readonly(
          "model_state",
          [](const PySensitivity& s) -> py::object {
            if (!s.r.model_partials) return py::none();
            return py::cast(Eigen::VectorXd(s.r.model_partials->X));
          },
          "of=\"model\": the state X the partials are taken at (rotating rotor DOF, nonrotating controls)")
      .def_property_readonly("wall_seconds", [](const PySensitivity& s) { return s.r.wall_seconds; })
      .def(
          "to_dict", [](const PySensitivity& s) { return to_python(sensitivity_json(s.r).dump()); },
          "everything `rotorad sensitivity --json` writes")
      .def("__repr__", [](const PySensitivity& s) {
        return "<rotorad.Sensitivity of " + std::string(to_string(s.r.of)) + ", " +
               std::to_string(s.r.parameters.size()) + " parameters>";
      });
  m.def("sensitivity", &sensitivity, py::arg("case"), py::arg("parameters"),
        "Derivatives of the trim, the linear model and its eigenvalues (or the model's own dE/dp, dY/dp at the "
        "trim state) with respect to case keys named as load_case's overrides name them (\"fuselage.cg.station\", "
        "\"tail.surfaces[0].area\"). of (\"trim\", \"linear\", \"eigenvalues\", \"model\"; default eigenvalues), "
        "relative_step (default 1e-3), and linearize's options "
        "(frame, azimuth, reduce, inputs) with the trim options. Raises CaseError for a key that is not a number in "
        "the case, TrimNotConverged when the trim does not converge.");
}

}  // namespace rotorad::python
