#include "io/case_parameter.h"

#include "io/model_from_case.h"

#include <fmt/format.h>

#include <iterator>
#include <memory>
#include <optional>
#include <utility>

namespace rotorad {

namespace {

// The coefficient a case key names (as --set names it), if the model can carry it as an AD input
// (ad/parameter_seeding.h).
std::optional<ad::ModelCoefficient> model_coefficient_of_key(const std::string& key) {
  using ad::ModelCoefficient;
  static constexpr std::pair<const char*, ModelCoefficient> keys[] = {
      {"fuselage.mass", ModelCoefficient::kFuselageMass},
      {"fuselage.inertia.ixx", ModelCoefficient::kFuselageIxx},
      {"fuselage.inertia.iyy", ModelCoefficient::kFuselageIyy},
      {"fuselage.inertia.izz", ModelCoefficient::kFuselageIzz},
      {"fuselage.inertia.ixy", ModelCoefficient::kFuselageIxy},
      {"fuselage.inertia.ixz", ModelCoefficient::kFuselageIxz},
      {"fuselage.inertia.iyz", ModelCoefficient::kFuselageIyz},
      {"environment.air_density", ModelCoefficient::kAirDensity},
      {"rotor.blade.mass", ModelCoefficient::kBladeMass},
      {"rotor.blade.cg[0]", ModelCoefficient::kBladeCgX},
      {"rotor.blade.cg[1]", ModelCoefficient::kBladeCgY},
      {"rotor.blade.cg[2]", ModelCoefficient::kBladeCgZ},
      {"rotor.first_offset", ModelCoefficient::kFirstOffset},
      {"rotor.aero.twist_root", ModelCoefficient::kTwistRoot},
      {"rotor.aero.twist_slope", ModelCoefficient::kTwistSlope},
      {"fuselage.cg.station", ModelCoefficient::kCgStation},
      {"fuselage.cg.buttline", ModelCoefficient::kCgButtline},
      {"fuselage.cg.waterline", ModelCoefficient::kCgWaterline},
      {"rotor.aero.semichord", ModelCoefficient::kSectionSemichord},
      {"tail.surfaces[0].area", ModelCoefficient::kTailSurfaceArea0},
      {"tail.surfaces[1].area", ModelCoefficient::kTailSurfaceArea1},
      {"tail.surfaces[2].area", ModelCoefficient::kTailSurfaceArea2},
      {"tail.surfaces[3].area", ModelCoefficient::kTailSurfaceArea3},
      {"tail.surfaces[4].area", ModelCoefficient::kTailSurfaceArea4},
      {"rotor.aero.lift_slope", ModelCoefficient::kSectionLiftSlope},
      {"rotor.aero.drag[0]", ModelCoefficient::kSectionDrag0},
      {"rotor.aero.drag[1]", ModelCoefficient::kSectionDrag1},
      {"rotor.aero.drag[2]", ModelCoefficient::kSectionDrag2},
      {"rotor.aero.camber_moment[0]", ModelCoefficient::kSectionCamberMoment0},
      {"rotor.aero.camber_moment[1]", ModelCoefficient::kSectionCamberMoment1},
      {"rotor.springs.stiffness[0]", ModelCoefficient::kSpringStiffnessX},
      {"rotor.springs.stiffness[1]", ModelCoefficient::kSpringStiffnessY},
      {"rotor.springs.stiffness[2]", ModelCoefficient::kSpringStiffnessZ},
      {"rotor.springs.damping[0]", ModelCoefficient::kSpringDampingX},
      {"rotor.springs.damping[1]", ModelCoefficient::kSpringDampingY},
      {"rotor.springs.damping[2]", ModelCoefficient::kSpringDampingZ},
      {"rotor.springs.lag_damper.stiffness", ModelCoefficient::kLagDamperStiffness},
      {"rotor.springs.lag_damper.damping", ModelCoefficient::kLagDamperDamping},
      {"rotor.springs.lag_damper.arm", ModelCoefficient::kLagDamperArm},
      {"rotor.springs.lag_damper.zero_angle", ModelCoefficient::kLagDamperZeroAngle},
  };
  static_assert(std::size(keys) == ad::kModelCoefficients, "one case key per model coefficient");
  for (const auto& [name, c] : keys)
    if (key == name) return c;
  return std::nullopt;
}

}  // namespace

analysis::CaseParameter case_parameter(const std::string& name_or_path, const std::vector<std::string>& overrides,
                                       const std::string& key, std::shared_ptr<const Model> base) {
  analysis::CaseParameter p;
  p.name = key;
  // the case file is read and parsed once; each rebuild copies the parsed document
  const CaseDocument document(name_or_path, overrides);
  p.value = document.number(key);
  p.coefficient = model_coefficient_of_key(key);  // exact partials where the model carries it
  p.rebuild = [document, key, base](double value) {
    // a TOML float in every case (an exponent), so that a float key never reads an integer
    const std::string with = fmt::format("{}={:.17e}", key, value);
    analysis::RebuiltCase r;
    try {
      r.c = document.build({with});
    } catch (const CaseError& e) {
      throw CaseError(e.file(), key,
                      fmt::format("cannot differentiate about this value: the case refuses {} = {:.17g} ({}: {})", key,
                                  value, e.key(), e.reason()));
    }
    std::vector<std::string> warnings;
    r.model = std::make_shared<const Model>(
        build_model(r.c, ModelBuildOptions{DownwashCache::kReadOnly, base.get()}, &warnings));
    return r;
  };
  return p;
}

}  // namespace rotorad
