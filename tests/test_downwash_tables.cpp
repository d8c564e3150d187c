// Downwash tables: the seed's grid with its gap, exact reproduction of the flat-wake values at
// the nodes, trilinear interpolation that AD passes through, the cache file with its inputs
// hash (rebuilt when the case changes), the validity fade, and the effect on the UH-60A tail.
#include "ad/derivative_check.h"
#include "core/flat_wake.h"
#include "io/downwash_tables.h"
#include "io/model_from_case.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

using namespace rotorad;

TEST_CASE("downwash angle grids follow the seed's divisions and gap", "[downwash]") {
  const std::array<double, 4> b{-1.4, -0.4, 0.4, 1.4};
  const auto a = downwash_angle_grid(b, 3, 8, 0.08);
  CHECK(a.size() == 4 + 8 + 9 + 3);
  CHECK(a.front() == Approx(-1.4));
  CHECK(a.back() == Approx(1.4));
  for (double v : a) CHECK(std::abs(v) >= 0.08 - 1e-12);  // nothing on the wake layer
  for (size_t i = 1; i < a.size(); ++i) CHECK(a[i] > a[i - 1]);
  const auto beta = downwash_angle_grid(b, 3, 8, 0.0);
  CHECK(beta.size() == 3 + 8 + 8 + 3 + 1);
}

TEST_CASE("tables reproduce the flat-wake model at the nodes and interpolate linearly", "[downwash]") {
  const Model model(load_case("uh60a").helicopter);
  const DownwashTableSet set = build_downwash_tables(model);
  REQUIRE(set.surfaces.size() == 3);
  REQUIRE_FALSE(set.tail_rotor.empty());
  const DownwashTable& t = set.surfaces[0];
  for (size_t ia : {0ul, 5ul, 12ul})
    for (size_t ib : {0ul, 11ul})
      for (size_t iv : {0ul, 3ul})
        CHECK(t.lookup(t.alpha[ia], t.beta[ib], t.speed[iv]) == Approx(t.at(ia, ib, iv)).epsilon(1e-12));
  // linear in each direction between nodes
  const double a_mid = 0.5 * (t.alpha[6] + t.alpha[7]);
  CHECK(t.lookup(a_mid, t.beta[3], t.speed[2]) == Approx(0.5 * (t.at(6, 3, 2) + t.at(7, 3, 2))));
  // AD: the slope inside a cell is the table's difference quotient
  using AD = AutoDiffN<8>;
  AD a(a_mid);
  a.derivatives().setZero();
  a.derivatives()(0) = 1.0;
  const AD f = t.lookup(a, AD(t.beta[3]), AD(t.speed[2]));
  CHECK(f.derivatives()(0) == Approx((t.at(7, 3, 2) - t.at(6, 3, 2)) / (t.alpha[7] - t.alpha[6])));
  // in edgewise flow straight aft, the stabilator behind the disk sees downwash
  const Vec3d p = model.C_FH().transpose() * (model.tail_surfaces()[0].p_ms_F - model.p_mh_F());
  CHECK(p.x() < 0.0);
  const double f_aft = t.lookup(0.05, 0.0, 140.0);
  CHECK(f_aft > 0.0);
}

TEST_CASE("lazy tables hold the eager tables' values bit for bit and compute only the nodes used", "[downwash]") {
  const Model model(load_case("uh60a").helicopter);
  const DownwashTableSet eager = build_downwash_tables(model, DownwashBuild::kEager);
  const DownwashTableSet lazy = build_downwash_tables(model, DownwashBuild::kLazy);
  REQUIRE(lazy.surfaces.size() == eager.surfaces.size());
  REQUIRE(lazy.tail_rotor.lazy);
  REQUIRE(lazy.tail_rotor.values.empty());
  CHECK_FALSE(lazy.tail_rotor.empty());
  // a lookup computes the 2 x 2 nodes of its cell (every speed of each), nothing else
  const DownwashTable& t = lazy.surfaces[1];
  REQUIRE(t.lazy);
  CHECK(t.lazy->computed_nodes() == 0);
  const double a = 0.5 * (t.alpha[6] + t.alpha[7]), b = 0.5 * (t.beta[3] + t.beta[4]);
  CHECK(t.lookup(a, b, 120.0) == eager.surfaces[1].lookup(a, b, 120.0));
  CHECK(t.lazy->computed_nodes() == 4);
  // every node equals the eager table's (the lazy one computing them as it goes)
  for (size_t j = 0; j <= lazy.surfaces.size(); ++j) {
    const DownwashTable& l = j < lazy.surfaces.size() ? lazy.surfaces[j] : lazy.tail_rotor;
    const DownwashTable& e = j < eager.surfaces.size() ? eager.surfaces[j] : eager.tail_rotor;
    REQUIRE(l.alpha == e.alpha);
    REQUIRE(l.beta == e.beta);
    REQUIRE(l.speed == e.speed);
    size_t differing = 0;
    for (size_t ia = 0; ia < e.alpha.size(); ++ia)
      for (size_t ib = 0; ib < e.beta.size(); ++ib)
        for (size_t iv = 0; iv < e.speed.size(); ++iv) differing += l.at(ia, ib, iv) != e.at(ia, ib, iv);
    CHECK(differing == 0);
    CHECK(l.lazy->computed_nodes() == e.alpha.size() * e.beta.size());
  }
  // a model that writes no cache gets lazy tables, and trims exactly as with the eager ones
  const Case c = load_case("uh60a");
  const Model off = build_model(c, ModelBuildOptions{DownwashCache::kOff});
  REQUIRE(off.tail_rotor_downwash().lazy);
  Model full(c.helicopter);
  full.set_downwash_tables(eager.surfaces, eager.tail_rotor);
  const Eigen::VectorXd X = rest_state(off);
  Eigen::VectorXd X100 = X;
  X100(off.layout().fd() + kRmx) = 100.0 * 1.68781;  // 100 kt forward
  for (const Eigen::VectorXd* x : std::initializer_list<const Eigen::VectorXd*>{&X, &X100}) {
    Eigen::VectorXd E1(off.layout().size_e()), Y1(off.layout().size_y()), E2 = E1, Y2 = Y1;
    evaluate<double>(off, Representation{}, *x, E1, Y1);
    evaluate<double>(full, Representation{}, *x, E2, Y2);
    CHECK(E1 == E2);
    CHECK(Y1 == Y2);
  }
  // the lazy model's tables are shared by its copies, not recomputed
  const Model copy = off;
  CHECK(copy.tail_rotor_downwash().lazy == off.tail_rotor_downwash().lazy);
}

TEST_CASE("tables at another rotor speed come from the base's nodes and equal a new build", "[downwash]") {
  Case c = load_case("uh60a");
  const Model base(c.helicopter);
  const DownwashTableSet base_tables = build_downwash_tables(base, DownwashBuild::kEager);
  Model with_base(c.helicopter);
  with_base.set_downwash_tables(base_tables.surfaces, base_tables.tail_rotor);
  c.helicopter.rotor.omega *= 1.001;
  const Model faster(c.helicopter);
  CHECK(downwash_inputs_hash(faster) != downwash_inputs_hash(base));
  CHECK(downwash_inputs_hash(faster, true) == downwash_inputs_hash(base, true));
  const auto derived = downwash_tables_at_rotor_speed(with_base, faster);
  REQUIRE(derived);
  const DownwashTableSet built = build_downwash_tables(faster, DownwashBuild::kEager);
  REQUIRE(derived->surfaces.size() == built.surfaces.size());
  double worst = 0.0, largest_change = 0.0;
  for (size_t j = 0; j <= built.surfaces.size(); ++j) {
    const DownwashTable& d = j < built.surfaces.size() ? derived->surfaces[j] : derived->tail_rotor;
    const DownwashTable& b = j < built.surfaces.size() ? built.surfaces[j] : built.tail_rotor;
    const DownwashTable& o = j < built.surfaces.size() ? base_tables.surfaces[j] : base_tables.tail_rotor;
    REQUIRE(d.lazy);
    for (size_t ia = 0; ia < b.alpha.size(); ++ia)
      for (size_t ib = 0; ib < b.beta.size(); ++ib)
        for (size_t iv = 0; iv < b.speed.size(); ++iv) {
          worst = std::max(worst, std::abs(d.at(ia, ib, iv) - b.at(ia, ib, iv)) / (1.0 + std::abs(b.at(ia, ib, iv))));
          largest_change = std::max(largest_change, std::abs(b.at(ia, ib, iv) - o.at(ia, ib, iv)));
        }
  }
  CHECK(largest_change > 1e-5);  // (the rotor speed moves the values: the test can fail)
  CHECK(worst <= 1e-13);
  // a geometry change is not a rotor speed's: built anew
  Case moved = load_case("uh60a");
  moved.helicopter.rotor.radius *= 1.001;
  CHECK_FALSE(downwash_tables_at_rotor_speed(with_base, Model(moved.helicopter)));
}

TEST_CASE("a lazy table read from several threads at once holds the eager values", "[downwash]") {
  const Model model(load_case("uh60a").helicopter);
  const DownwashTable eager = build_downwash_tables(model, DownwashBuild::kEager).tail_rotor;
  const DownwashTable lazy = build_downwash_tables(model, DownwashBuild::kLazy).tail_rotor;
  std::vector<size_t> differing(4, 0);
  std::vector<std::thread> threads;
  for (size_t k = 0; k < differing.size(); ++k)
    threads.emplace_back([&, k] {
      // every thread walks all nodes, each from another start, so that they meet on the same nodes
      const size_t na = eager.alpha.size(), nb = eager.beta.size();
      for (size_t n = 0; n < na * nb; ++n) {
        const size_t node = (n + k * na * nb / differing.size()) % (na * nb);
        for (size_t iv = 0; iv < eager.speed.size(); ++iv)
          differing[k] += lazy.at(node / nb, node % nb, iv) != eager.at(node / nb, node % nb, iv);
      }
    });
  for (auto& t : threads) t.join();
  for (size_t d : differing) CHECK(d == 0);
  CHECK(lazy.lazy->computed_nodes() == eager.alpha.size() * eager.beta.size());
}

TEST_CASE("the table file is reused, and rebuilt when the case changes", "[downwash]") {
  namespace fs = std::filesystem;
  const std::string text = test::read_source_file("cases/uh60a.toml");
  const std::string path = test::write_temp_file("wake_case.toml", text);
  const std::string table = fs::path(path).parent_path() / "wake_case.downwash.cbor";  // the cache is CBOR
  fs::remove(table);
  const Case c = load_case(path);
  CHECK(default_downwash_path(c) == table);
  const Model m1 = build_model(c);
  REQUIRE(fs::exists(table));
  CHECK(m1.has_downwash());
  const auto hash1 = downwash_inputs_hash(m1);
  CHECK(read_downwash_file(table, m1).has_value());
  // a changed fin position invalidates the cached file
  const Case c2 = load_case(path, {"tail.surfaces[2].station=58.5"});
  const Model m2(c2.helicopter);
  CHECK(downwash_inputs_hash(m2) != hash1);
  CHECK_FALSE(read_downwash_file(table, m2).has_value());
  build_model(c2);  // rebuilds and rewrites
  CHECK(read_downwash_file(table, m2).has_value());
  // the command writes the same tables
  const std::string out = fs::path(path).parent_path() / "cli.downwash.json";
  const auto r = test::run_cli("downwash " + path + " --out " + out);
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(read_downwash_file(out, m1).has_value());
  // JSON (--out x.json) and the CBOR cache hold the same tables, bit for bit
  build_model(c);  // the cache back at c's tables
  const auto from_json = read_downwash_file(out, m1), from_cbor = read_downwash_file(table, m1);
  REQUIRE(from_json);
  REQUIRE(from_cbor);
  REQUIRE(from_json->surfaces.size() == from_cbor->surfaces.size());
  for (double a : {-0.3, 0.1, 0.7})
    for (double v : {30.0, 150.0})
      for (size_t j = 0; j < from_json->surfaces.size(); ++j)
        CHECK(from_json->surfaces[j].lookup(a, -0.2, v) == from_cbor->surfaces[j].lookup(a, -0.2, v));
  CHECK(from_json->tail_rotor.lookup(0.2, 0.1, 100.0) == from_cbor->tail_rotor.lookup(0.2, 0.1, 100.0));
  {  // the cache is binary, the --out file text
    std::ifstream bin(table, std::ios::binary), txt(out);
    CHECK(bin.peek() != '{');
    CHECK(txt.peek() == '{');
  }
  // a corrupt file is rebuilt, never used
  std::ofstream(table) << "{ not json";
  CHECK_FALSE(read_downwash_file(table, m1).has_value());
  CHECK(build_model(c).has_downwash());
}

TEST_CASE("the flat-wake validity fade", "[downwash]") {
  const double ct = 0.006, limit = 1.63 * std::sqrt(ct);
  CHECK(flat_wake_validity(1.2 * limit, ct) == 1.0);
  CHECK(flat_wake_validity(0.4 * limit, ct) == 0.0);
  const double mid = flat_wake_validity(0.75 * limit, ct);
  CHECK(mid > 0.0);
  CHECK(mid < 1.0);
  // continuous at both ends
  CHECK(flat_wake_validity(limit * (1 - 1e-9), ct) == Approx(1.0).epsilon(1e-6));
  CHECK(flat_wake_validity(0.5 * limit * (1 + 1e-9), ct) == Approx(0.0).margin(1e-6));
}

TEST_CASE("the wake changes the UH-60A tail loads at 100 kt, and AD agrees with differences", "[downwash][model]") {
  const Case on = load_case("uh60a");
  const Case off = load_case("uh60a", {"tail.wake.enabled=false"});
  const Model m_on = build_model(on), m_off = build_model(off);
  CHECK(m_on.has_downwash());
  CHECK_FALSE(m_off.has_downwash());
  const Layout& L = m_on.layout();
  Eigen::VectorXd X = rest_state(m_on);
  X(L.fd() + kRmx) = 168.8;        // 100 kt
  X(L.x()) = 0.02;                 // induced inflow: the wake goes down behind the disk
  X(L.theta() + 2 * L.nb) = 0.25;  // pitch of every blade (rotating): positive thrust
  for (int k = 1; k < L.nb; ++k) X(L.theta() + 2 * L.nb + k) = 0.25;
  Eigen::VectorXd E_on, Y_on, E_off, Y_off;
  RotorSummary<double> s;
  ad::evaluate_double(m_on, Representation{}, X, E_on, Y_on, &s);
  ad::evaluate_double(m_off, Representation{}, X, E_off, Y_off);
  REQUIRE(s.thrust_coefficient > 0.0);
  INFO("C_T " << s.thrust_coefficient);
  // the downwash lowers the stabilator's angle of attack: a nose-up change of pitch moment
  CHECK(E_on(L.f_eq() + kThetaY) != Approx(E_off(L.f_eq() + kThetaY)).epsilon(1e-6));
  const ad::DerivativeCheck r = ad::check_derivatives(m_on, Representation{}, X);
  for (const auto& b : r.blocks) {
    INFO("block " << ad::block_name(b.block) << " " << b.worst_entry);
    CHECK(b.agrees());
  }
}
