// The ADOL-C (taped adouble) instantiation of the same templated model gives the Eigen
// AutoDiffScalar Jacobian to round-off, on every built-in case, rotating and nonrotating.
#include "ad/adolc_jacobian.h"
#include "ad/jacobian.h"
#include "io/model_from_case.h"

#include <catch2/catch.hpp>

#include <numeric>

using namespace rotorad;

TEST_CASE("ADOL-C and Eigen AD Jacobians agree to round-off", "[ad][adolc]") {
#ifdef ROTORAD_FEW_SCALARS
  WARN("skipped: this build (ROTORAD_FEW_SCALARS) has no ADOL-C instantiation");
  return;
#endif
  Representation nonrot;
  nonrot.rotor_nonrotating = nonrot.controls_nonrotating = nonrot.outputs_nonrotating = true;
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    const Model model = build_model(load_case(name));
    const Layout& L = model.layout();
    std::vector<int> cols(L.size_x());
    std::iota(cols.begin(), cols.end(), 0);
    for (const Representation& rep : {Representation{}, nonrot}) {
      const Eigen::VectorXd X = random_state(model, 12u, 0.08);
      Eigen::MatrixXd aE, aY, eE, eY;
      ad::adolc_jacobian(model, rep, X, cols, aE, aY);
      ad::jacobian(model, rep, X, cols, eE, eY);
      INFO(name);
      CHECK((aE - eE).cwiseAbs().maxCoeff() <= 1e-11 * (1.0 + eE.cwiseAbs().maxCoeff()));
      CHECK((aY - eY).cwiseAbs().maxCoeff() <= 1e-11 * (1.0 + eY.cwiseAbs().maxCoeff()));
    }
  }
}
