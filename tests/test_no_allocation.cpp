// The evaluation hot path allocates nothing on the heap, in double and in the fixed-chunk AD
// type, once E and Y are presized (the Pinocchio Model/Data discipline).
#include "core/helicopter.h"
#include "io/model_from_case.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>

// AddressSanitizer replaces malloc itself: the interposition below would bypass its allocator
// and crash, so a sanitizer build only reports the test as skipped (g++: __SANITIZE_ADDRESS__,
// clang: __has_feature). ROTORAD_FEW_SCALARS builds have no 16-wide instantiation to count.
#if defined(__SANITIZE_ADDRESS__)
#define ROTORAD_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROTORAD_TEST_UNDER_ASAN 1
#endif
#endif

#ifdef ROTORAD_TEST_UNDER_ASAN
TEST_CASE("evaluate does not allocate", "[performance][model]") {
  WARN("skipped: AddressSanitizer owns malloc, the allocation counter cannot interpose it");
  SUCCEED();
}
#else
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// Count every heap allocation by interposing malloc (operator new and Eigen's aligned
// allocator both end there on glibc).
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}

using namespace rotorad;

namespace {

template <typename T>
long allocations_during_evaluate(const Model& model, const Representation& rep, const Eigen::VectorXd& Xd) {
  const Layout& L = model.layout();
  VectorX<T> X(L.size_x()), E(L.size_e()), Y(L.size_y());
  for (int i = 0; i < L.size_x(); ++i) X(i) = T(Xd(i));
  if constexpr (is_autodiff_v<T>) {
    for (int i = 0; i < L.size_x(); ++i) X(i).derivatives().setZero(8);
    X(L.f()).derivatives()(0) = 1.0;
  }
  if constexpr (is_second_order_v<T>) {  // a Jacobian direction and a tangent
    X(L.f()).j(0) = 1.0;
    X(L.f() + 1).t(0) = 1.0;
  }
  RotorSummary<T> summary;
  evaluate<T>(model, rep, X, E, Y, &summary);  // warm-up
  g_allocations = 0;
  g_counting = true;
  evaluate<T>(model, rep, X, E, Y, &summary);
  g_counting = false;
  return g_allocations.load();
}

}  // namespace

TEST_CASE("evaluate does not allocate", "[performance][model]") {
  Representation nonrot;
  nonrot.rotor_nonrotating = nonrot.controls_nonrotating = nonrot.outputs_nonrotating = true;
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    const Model model = build_model(load_case(name));
    const Eigen::VectorXd X = test::random_state(model, 4u, 0.05);
    for (const Representation& rep : {Representation{}, nonrot}) {
      INFO(name);
      CHECK(allocations_during_evaluate<double>(model, rep, X) == 0);
      CHECK(allocations_during_evaluate<AutoDiffN<8> >(model, rep, X) == 0);
#ifndef ROTORAD_FEW_SCALARS
      CHECK(allocations_during_evaluate<AutoDiffN<16> >(model, rep, X) == 0);
      CHECK(allocations_during_evaluate<SecondOrderScalar>(model, rep, X) == 0);
#endif
    }
    // the counter works: dynamic-size derivatives allocate at every operation
    CHECK(allocations_during_evaluate<AutoDiffDynamic>(model, Representation{}, X) > 100);
  }
}
#endif  // ROTORAD_TEST_UNDER_ASAN
