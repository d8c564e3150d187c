#include "ad/parameter_seeding.h"

#include "core/section_aero_greenberg.h"
#include "core/springs.h"

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace rotorad::ad {

namespace {

constexpr int kCoefficients = kModelCoefficients;
using Directions = std::array<int, kCoefficients>;  // AD direction of each coefficient, -1: not seeded

int direction(const Directions& d, ModelCoefficient c) { return d[static_cast<size_t>(c)]; }

// The model's Greenberg section with its coefficients seeded: for the seed-carrying scalars
// (SeedScalar, SecondOrderScalar: core/scalar.h) each is seeded; other scalars see `base`.
struct SeededGreenbergSection {
  GreenbergSection base;
  Directions directions;

  template <typename T>
  SectionLoads<T> operator()(const SectionFlow<T>& flow) const {
    if constexpr (carries_seeds_v<T>) {
      const GreenbergCoefficients<double> k = base.coefficients();
      const auto at = [&](double v, ModelCoefficient c) { return seed_input<T>(v, direction(directions, c)); };
      const GreenbergCoefficients<T> s{
          at(k.lift_slope, ModelCoefficient::kSectionLiftSlope),
          {at(k.drag[0], ModelCoefficient::kSectionDrag0), at(k.drag[1], ModelCoefficient::kSectionDrag1),
           at(k.drag[2], ModelCoefficient::kSectionDrag2)},
          {at(k.camber_moment[0], ModelCoefficient::kSectionCamberMoment0),
           at(k.camber_moment[1], ModelCoefficient::kSectionCamberMoment1)},
          at(k.semichord, ModelCoefficient::kSectionSemichord),
          at(k.density, ModelCoefficient::kAirDensity)};
      return greenberg_section_loads(flow, base.p, s, base.velocity_epsilon);
    } else {
      return base(flow);
    }
  }
};

// The springs of either built-in type with K_x..K_z, C_x..C_z seeded (Springs: NonorthogonalSprings,
// whose vectors are ordered flap, lag, torsion, or OrthogonalSprings, ordered x, y, z).
template <class Springs>
struct SeededSprings {
  Springs base;
  Eigen::Vector3d stiffness_xyz, damping_xyz;  // the case's K_x, K_y, K_z and C_x, C_y, C_z
  Directions directions;

  template <typename T>
  Vec3<T> operator()(const HingeState<T>& s) const {
    if constexpr (carries_seeds_v<T>) {
      Vec3<T> K, C;
      for (int i = 0; i < 3; ++i) {
        K(i) =
            seed_input<T>(stiffness_xyz(i), directions[static_cast<size_t>(ModelCoefficient::kSpringStiffnessX) + i]);
        C(i) = seed_input<T>(damping_xyz(i), directions[static_cast<size_t>(ModelCoefficient::kSpringDampingX) + i]);
      }
      if constexpr (std::is_same_v<Springs, NonorthogonalSprings>) {  // (flap, lag, torsion) = (y, z, x)
        const Vec3<T> K_fls(K(1), K(2), K(0)), C_fls(C(1), C(2), C(0));
        return Springs::moments(s, K_fls, C_fls);
      } else {
        return Springs::moments(s, K, C);
      }
    } else {
      return base(s);
    }
  }
};

struct SeededLagDamper {
  LinearLagDamper base;
  Directions directions;

  template <typename T>
  Vec3<T> operator()(const HingeState<T>& s) const {
    if constexpr (carries_seeds_v<T>) {
      return LinearLagDamper::moments(
          s, seed_input<T>(base.stiffness, direction(directions, ModelCoefficient::kLagDamperStiffness)),
          seed_input<T>(base.damping, direction(directions, ModelCoefficient::kLagDamperDamping)),
          seed_input<T>(base.arm, direction(directions, ModelCoefficient::kLagDamperArm)),
          seed_input<T>(base.zero_angle, direction(directions, ModelCoefficient::kLagDamperZeroAngle)));
    } else {
      return base(s);
    }
  }
};

enum class Component { kSection, kSprings, kLagDamper, kModelData };
Component component_of(ModelCoefficient c) {
  if (c <= ModelCoefficient::kSectionSemichord) return Component::kSection;
  if (c <= ModelCoefficient::kSpringDampingZ) return Component::kSprings;
  if (c <= ModelCoefficient::kLagDamperZeroAngle) return Component::kLagDamper;
  return Component::kModelData;
}
// The model-level seed (core/model.h) of a kModelData coefficient.
ModelSeed model_seed_of(ModelCoefficient c) {
  return static_cast<ModelSeed>(static_cast<int>(ModelSeed::kFuselageMass) +
                                (static_cast<int>(c) - static_cast<int>(ModelCoefficient::kFuselageMass)));
}
// The air density is model data that the section's component holds too.
bool enters_section(ModelCoefficient c) {
  return component_of(c) == Component::kSection || c == ModelCoefficient::kAirDensity;
}
static_assert(static_cast<int>(ModelCoefficient::kTailSurfaceArea4) -
                      static_cast<int>(ModelCoefficient::kFuselageMass) + 1 ==
                  kModelSeeds,
              "one model coefficient per model seed, in the same order");
static_assert(static_cast<int>(ModelCoefficient::kCgWaterline) - static_cast<int>(ModelCoefficient::kFuselageMass) ==
                  static_cast<int>(ModelSeed::kCgWaterline) - static_cast<int>(ModelSeed::kFuselageMass),
              "the model coefficients in the order of the model seeds");

}  // namespace

bool can_seed(const Model& model, ModelCoefficient c) {
  // the built-in component its parameters describe, by the name Model's constructor gives it (a
  // replaced one has its own)
  const SpringParameters& s = model.parameters().rotor.springs;
  const std::string spring = model.spring_model().name();
  switch (component_of(c)) {
    case Component::kSection: return model.section_aero_model().name() == "greenberg";
    case Component::kSprings:
      return (s.type == SpringType::kNonorthogonal && spring == "nonorthogonal") ||
             (s.type == SpringType::kOrthogonal && spring == "orthogonal");
    case Component::kLagDamper:
      return s.type == SpringType::kUser && s.user_model == "linear-lag-damper" && spring == "linear-lag-damper";
    case Component::kModelData: {              // read by the evaluation itself; a tail surface the model has
      if (c == ModelCoefficient::kAirDensity)  // also in the section, and the fuselage's loads by their linearity
        return model.section_aero_model().name() == "greenberg" &&
               (model.fuselage_aero_model().name() == "drag-area" || model.fuselage_aero_model().name() == "table");
      if (c == ModelCoefficient::kFirstOffset) {
        // The loader's default aerodynamic span ends at the tip, x2 = R - e - f, and so moves with
        // e in a rebuilt case; a seeded e would hold it. Where x2 is that default (or given equal
        // to it, which the model cannot tell apart), e is differenced.
        const RotorParameters& r = model.parameters().rotor;
        return r.aero.x2 != r.radius - r.first_offset - r.second_offset;
      }
      const int surface = static_cast<int>(c) - static_cast<int>(ModelCoefficient::kTailSurfaceArea0);
      return surface < 0 || surface < static_cast<int>(model.tail_surfaces().size());
    }
  }
  return false;
}

namespace {

// The model's coefficient c in P (the field the case key names).
double& coefficient_in(HelicopterParameters& P, ModelCoefficient c) {
  SectionAeroParameters& a = P.rotor.aero;
  SpringParameters& s = P.rotor.springs;
  switch (c) {
    case ModelCoefficient::kSectionLiftSlope: return a.lift_slope;
    case ModelCoefficient::kSectionDrag0: return a.drag[0];
    case ModelCoefficient::kSectionDrag1: return a.drag[1];
    case ModelCoefficient::kSectionDrag2: return a.drag[2];
    case ModelCoefficient::kSectionCamberMoment0: return a.camber_moment[0];
    case ModelCoefficient::kSectionCamberMoment1: return a.camber_moment[1];
    case ModelCoefficient::kSectionSemichord: return a.semichord;
    case ModelCoefficient::kSpringStiffnessX: return s.stiffness(0);
    case ModelCoefficient::kSpringStiffnessY: return s.stiffness(1);
    case ModelCoefficient::kSpringStiffnessZ: return s.stiffness(2);
    case ModelCoefficient::kSpringDampingX: return s.damping(0);
    case ModelCoefficient::kSpringDampingY: return s.damping(1);
    case ModelCoefficient::kSpringDampingZ: return s.damping(2);
    case ModelCoefficient::kLagDamperStiffness: return s.lag_damper_stiffness;
    case ModelCoefficient::kLagDamperDamping: return s.lag_damper_damping;
    case ModelCoefficient::kLagDamperArm: return s.lag_damper_arm;
    case ModelCoefficient::kLagDamperZeroAngle: return s.lag_damper_zero_angle;
    default: break;  // the model's own data: Model::set_seeded_parameter
  }
  throw std::invalid_argument("coefficient_in: unknown coefficient");
}

// A copy of `model` whose section (if `section`) and spring (if `springs`) components are the
// seeded ones, with their coefficients from P (the model's own, or one changed) and the seeds in
// `directions`.
Model copy_with_seeded_components(const Model& model, const HelicopterParameters& P, const Directions& directions,
                                  bool section, bool springs) {
  Model copy = model;
  if (section) {
    SeededGreenbergSection m;
    m.base.p = P.rotor.aero;
    m.base.density = P.environment.air_density;
    m.base.velocity_epsilon = model.velocity_epsilon();
    m.directions = directions;
    copy.set_section_aero_model(
        std::make_shared<SectionAeroModelAdapter<SeededGreenbergSection>>(m, "greenberg (seeded)"));
  }
  if (springs) {  // as core/model.cpp's default_spring_model builds them
    const SpringParameters& s = P.rotor.springs;
    if (s.type == SpringType::kNonorthogonal) {
      SeededSprings<NonorthogonalSprings> m;
      m.base.stiffness_fls = Eigen::Vector3d(s.stiffness(1), s.stiffness(2), s.stiffness(0));
      m.base.damping_fls = Eigen::Vector3d(s.damping(1), s.damping(2), s.damping(0));
      m.stiffness_xyz = s.stiffness;
      m.damping_xyz = s.damping;
      m.directions = directions;
      copy.set_spring_model(
          std::make_shared<SpringModelAdapter<SeededSprings<NonorthogonalSprings>>>(m, "nonorthogonal (seeded)"));
    } else if (s.type == SpringType::kOrthogonal) {
      SeededSprings<OrthogonalSprings> m;
      m.base.stiffness_xyz = s.stiffness;
      m.base.damping_xyz = s.damping;
      m.stiffness_xyz = s.stiffness;
      m.damping_xyz = s.damping;
      m.directions = directions;
      copy.set_spring_model(
          std::make_shared<SpringModelAdapter<SeededSprings<OrthogonalSprings>>>(m, "orthogonal (seeded)"));
    } else {
      SeededLagDamper m;
      m.base = LinearLagDamper{s.lag_damper_stiffness, s.lag_damper_damping, s.lag_damper_arm, s.lag_damper_zero_angle};
      m.directions = directions;
      copy.set_spring_model(std::make_shared<SpringModelAdapter<SeededLagDamper>>(m, "linear-lag-damper (seeded)"));
    }
  }
  return copy;
}

}  // namespace

Model seeded_copy(const Model& model, const std::vector<ModelCoefficient>& coefficients) {
  if (static_cast<int>(coefficients.size()) > kSeedDirections)
    throw std::invalid_argument("seeded_copy: more coefficients than seed directions");
  Directions directions;
  directions.fill(-1);
  bool section = false, springs = false;
  for (size_t k = 0; k < coefficients.size(); ++k) {
    if (!can_seed(model, coefficients[k]))
      throw std::invalid_argument("seeded_copy: the model's component is not the built-in one its parameters describe");
    int& d = directions[static_cast<size_t>(coefficients[k])];
    if (d >= 0) throw std::invalid_argument("seeded_copy: a coefficient given twice");
    d = static_cast<int>(k);
    const Component component = component_of(coefficients[k]);
    if (enters_section(coefficients[k])) section = true;
    if (component == Component::kSprings || component == Component::kLagDamper) springs = true;
  }
  Model copy = copy_with_seeded_components(model, model.parameters(), directions, section, springs);
  for (size_t k = 0; k < coefficients.size(); ++k)
    if (component_of(coefficients[k]) == Component::kModelData)
      copy.set_seed_direction(model_seed_of(coefficients[k]), static_cast<int>(k));
  return copy;
}

Model coefficient_copy(const Model& model, ModelCoefficient c, double value) {
  if (!can_seed(model, c))
    throw std::invalid_argument(
        "coefficient_copy: the model's component is not the built-in one its parameters describe");
  if (component_of(c) == Component::kModelData) {  // the copy's parameters hold the value
    HelicopterParameters P = model.parameters();
    if (c == ModelCoefficient::kAirDensity) P.environment.air_density = value;
    Directions none;
    none.fill(-1);
    Model copy = enters_section(c) ? copy_with_seeded_components(model, P, none, true, false) : model;
    copy.set_seeded_parameter(model_seed_of(c), value);
    return copy;
  }
  HelicopterParameters P = model.parameters();
  coefficient_in(P, c) = value;
  Directions none;
  none.fill(-1);
  const bool section = component_of(c) == Component::kSection;
  return copy_with_seeded_components(model, P, none, section, !section);
}

VectorX<SeedScalar> to_seed_scalar(const Eigen::VectorXd& X) {
  VectorX<SeedScalar> x(X.size());
  for (Eigen::Index i = 0; i < X.size(); ++i) x(i) = seed_input<SeedScalar>(X(i), -1);
  return x;
}

Eigen::MatrixXd seed_derivatives(const VectorX<SeedScalar>& v, int n) {
  Eigen::MatrixXd d(v.size(), n);
  for (Eigen::Index i = 0; i < v.size(); ++i) d.row(i) = v(i).derivatives().head(n).transpose();
  return d;
}

void coefficient_partials(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                          const std::vector<ModelCoefficient>& coefficients, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY) {
  const Layout& L = model.layout();
  if (X.size() != L.size_x()) throw std::invalid_argument("coefficient_partials: X has the wrong size");
  const Eigen::Index n = static_cast<Eigen::Index>(coefficients.size());
  dE.resize(L.size_e(), n);
  dY.resize(L.size_y(), n);
  const VectorX<SeedScalar> x = to_seed_scalar(X);
  for (Eigen::Index first = 0; first < n; first += kSeedDirections) {  // kSeedDirections per pass
    const Eigen::Index count = std::min<Eigen::Index>(kSeedDirections, n - first);
    const std::vector<ModelCoefficient> pass(coefficients.begin() + first, coefficients.begin() + first + count);
    const Model seeded_model = seeded_copy(model, pass);
    VectorX<SeedScalar> E(L.size_e()), Y(L.size_y());
    evaluate<SeedScalar>(seeded_model, rep, x, E, Y);
    dE.middleCols(first, count) = seed_derivatives(E, static_cast<int>(count));
    dY.middleCols(first, count) = seed_derivatives(Y, static_cast<int>(count));
  }
}

}  // namespace rotorad::ad
