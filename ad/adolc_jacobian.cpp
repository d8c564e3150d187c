#include "ad/adolc_jacobian.h"

#include <adolc/adolc.h>

#include <stdexcept>

namespace rotorad::ad {

void adolc_jacobian(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                    const std::vector<int>& columns, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY) {
#ifdef ROTORAD_FEW_SCALARS
  (void)model, (void)rep, (void)X, (void)columns, (void)dE, (void)dY;
  throw std::runtime_error("adolc_jacobian: this build (ROTORAD_FEW_SCALARS) has no ADOL-C instantiation");
#else
  const Layout& L = model.layout();
  const int n = static_cast<int>(columns.size());
  const int m = L.size_e() + L.size_y();
  constexpr short kTag = 17;
  std::vector<double> x(n), outputs(m);
  for (int j = 0; j < n; ++j) x[j] = X(columns[j]);
  trace_on(kTag);
  {
    VectorX<adouble> Xa(L.size_x()), Ea(L.size_e()), Ya(L.size_y());
    for (int i = 0; i < L.size_x(); ++i) Xa(i) = X(i);  // passive unless marked below
    for (int j = 0; j < n; ++j) Xa(columns[j]) <<= x[j];
    evaluate<adouble>(model, rep, Xa, Ea, Ya);
    for (int i = 0; i < L.size_e(); ++i) Ea(i) >>= outputs[i];
    for (int i = 0; i < L.size_y(); ++i) Ya(i) >>= outputs[L.size_e() + i];
  }
  trace_off();
  dE.resize(L.size_e(), n);
  dY.resize(L.size_y(), n);
  if (n == 0) return;
  std::vector<double> storage(static_cast<size_t>(m) * n);
  std::vector<double*> rows(m);
  for (int i = 0; i < m; ++i) rows[i] = storage.data() + static_cast<size_t>(i) * n;
  if (jacobian(kTag, m, n, x.data(), rows.data()) < 0) throw std::runtime_error("ADOL-C jacobian failed");
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      if (i < L.size_e())
        dE(i, j) = rows[i][j];
      else
        dY(i - L.size_e(), j) = rows[i][j];
    }
#endif
}

}  // namespace rotorad::ad
