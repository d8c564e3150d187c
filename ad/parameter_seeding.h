// Model coefficients as AD inputs: exact partial derivatives of E, Y and of a trim's
// residual with respect to coefficients of the model's built-in components, by seeding them into
// a copy of the model, instead of differencing rebuilt models.
//
// The coefficients carried this way are those of the built-in replaceable components: the Greenberg
// section aerodynamics (core/section_aero_greenberg.h) and the hinge springs, dampers and the lag
// damper (core/springs.h). Each enters the model only in its component, so the derivative of the
// component's loads is the whole partial derivative. A model whose component was replaced
// (Model::set_section_aero_model, set_spring_model) cannot be seeded there; callers difference.
// And parameters of the model's own data that the evaluation reads directly, through
// Model::seeded_value (core/model.h ModelSeed): the fuselage's mass, principal moments of inertia
// and c.g., the air density, the blade's mass and c.g., the first hinge offset, the blade twist
// and the tail surfaces' areas. The air density enters the section component too (it is seeded
// there as well), and the fuselage's loads by their linearity in it: it is carried only with the
// built-in section and fuselage models.
#pragma once

#include "core/helicopter.h"
#include "core/scalar.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace rotorad::ad {

enum class ModelCoefficient {
  kSectionLiftSlope,      // rotor.aero.lift_slope, a
  kSectionDrag0,          // rotor.aero.drag[0], d0
  kSectionDrag1,          // rotor.aero.drag[1], d1
  kSectionDrag2,          // rotor.aero.drag[2], d2
  kSectionCamberMoment0,  // rotor.aero.camber_moment[0], m0
  kSectionCamberMoment1,  // rotor.aero.camber_moment[1], m1
  kSectionSemichord,      // rotor.aero.semichord, b
  kSpringStiffnessX,      // rotor.springs.stiffness[0], K_x (torsion), nonorthogonal or orthogonal springs
  kSpringStiffnessY,      // rotor.springs.stiffness[1], K_y (flap)
  kSpringStiffnessZ,      // rotor.springs.stiffness[2], K_z (lag)
  kSpringDampingX,        // rotor.springs.damping[0], C_x
  kSpringDampingY,        // rotor.springs.damping[1], C_y
  kSpringDampingZ,        // rotor.springs.damping[2], C_z
  kLagDamperStiffness,    // rotor.springs.lag_damper.stiffness, the linear-lag-damper user model
  kLagDamperDamping,      // rotor.springs.lag_damper.damping
  kLagDamperArm,          // rotor.springs.lag_damper.arm
  kLagDamperZeroAngle,    // rotor.springs.lag_damper.zero_angle
  // the model's own data, read at evaluation time (core/model.h ModelSeed)
  kFuselageMass,  // fuselage.mass
  kFuselageIxx,   // fuselage.inertia.ixx
  kFuselageIyy,   // fuselage.inertia.iyy
  kFuselageIzz,   // fuselage.inertia.izz
  kFuselageIxy,   // fuselage.inertia.ixy, .ixz, .iyz
  kFuselageIxz,
  kFuselageIyz,
  kAirDensity,  // environment.air_density (also the section's)
  kBladeMass,   // rotor.blade.mass
  kBladeCgX,    // rotor.blade.cg[0..2]
  kBladeCgY,
  kBladeCgZ,
  kFirstOffset,  // rotor.first_offset
  kTwistRoot,    // rotor.aero.twist_root
  kTwistSlope,   // rotor.aero.twist_slope
  kCgStation,    // fuselage.cg.station, .buttline, .waterline
  kCgButtline,
  kCgWaterline,
  kTailSurfaceArea0,  // tail.surfaces[i].area is kTailSurfaceArea0 + i, i < kMaxSeededTailSurfaces
  kTailSurfaceArea1,
  kTailSurfaceArea2,
  kTailSurfaceArea3,
  kTailSurfaceArea4,
};
inline constexpr int kModelCoefficients = static_cast<int>(ModelCoefficient::kTailSurfaceArea4) + 1;

// coefficients per seeded copy (SeedScalar = AutoDiffN<8>, core/scalar.h)
using ::rotorad::kSeedDirections;
using ::rotorad::SeedScalar;

// Whether `model` carries c as written in its parameters (the component c belongs to is the
// built-in one its parameters describe).
bool can_seed(const Model& model, ModelCoefficient c);

// A copy of `model` in which coefficients[k] carries AD direction k when the model is evaluated
// with SeedScalar, and tangent k with SecondOrderScalar (ad/second_order.h; k < kTangentDirections,
// a copy with more seeds gives NaN there), and only then (every other scalar type sees the plain
// model). Evaluated with the
// state's derivatives zero, the derivative parts are the exact partials in the coefficients. At
// most kSeedDirections coefficients, none twice, each can_seed(). Nothing but the evaluations of
// this header should see the copy: an AD Jacobian in X of SeedScalar width would mix the seeds in.
Model seeded_copy(const Model& model, const std::vector<ModelCoefficient>& coefficients);

// A copy of `model` with coefficient c at `value` (can_seed(model, c) must hold): the model a case
// rebuilt with that value gives, since c enters only its component, without rebuilding the case.
// Sensitivities difference along the trim's tangent on these where they still difference
// (the reported outputs). No bound of the case applies to the value.
Model coefficient_copy(const Model& model, ModelCoefficient c, double value);

// The exact partials of E and Y at the double state X in `coefficients` (any number: passes of
// kSeedDirections).
void coefficient_partials(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                          const std::vector<ModelCoefficient>& coefficients, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY);

// X as a SeedScalar vector with zero derivatives.
VectorX<SeedScalar> to_seed_scalar(const Eigen::VectorXd& X);
// The derivative parts of v, first `n` directions: v.size() x n.
Eigen::MatrixXd seed_derivatives(const VectorX<SeedScalar>& v, int n);

}  // namespace rotorad::ad
