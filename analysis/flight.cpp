#include "analysis/flight.h"

#include "core/units.h"
#include "core/case_error.h"
#include "core/input_units.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorad::analysis {

namespace {
using units::kRadPerDeg;
}

double knots_to_case(const HelicopterParameters& P, double kt) {
  switch (P.units) {
    case UnitSystem::kFtSlugS: return kt * 1.6878098571;
    case UnitSystem::kSI: return kt * 0.5144444444;
    case UnitSystem::kNondimensional: return kt * P.rotor.omega * P.rotor.radius;
  }
  return kt;
}

double ft_min_to_case(const HelicopterParameters& P, double fpm) {
  switch (P.units) {
    case UnitSystem::kFtSlugS: return fpm / 60.0;
    case UnitSystem::kSI: return fpm * 0.3048 / 60.0;
    case UnitSystem::kNondimensional: return fpm * P.rotor.omega * P.rotor.radius;
  }
  return fpm;
}

trim::FlightCondition flight_condition(const FlightSpec& o, const HelicopterParameters& P) {
  // every number finite, named as the options name it
  const auto finite = [](double v, const char* option) {
    if (!std::isfinite(v)) throw OptionError(option, "must be a finite number");
  };
  finite(o.speed_kt, o.ground_speed ? "ground_speed" : "speed");
  finite(o.climb_ft_per_min, "climb");
  finite(o.track_deg, "track");
  if (o.wind) finite(o.wind->speed_kt, "wind"), finite(o.wind->from_deg, "wind");
  finite(o.heading_offset_deg, "heading");
  if (o.sideslip_deg) finite(*o.sideslip_deg, "sideslip");
  finite(o.turn_rate_deg_per_s, "turn_rate");
  trim::FlightCondition f;
  f.speed_kind = o.ground_speed ? trim::FlightCondition::Speed::kGroundSpeed : trim::FlightCondition::Speed::kAirspeed;
  f.speed = knots_to_case(P, o.speed_kt);
  f.climb_rate = ft_min_to_case(P, o.climb_ft_per_min);
  f.track = o.track_deg * kRadPerDeg;
  if (o.wind) {
    f.wind_speed = knots_to_case(P, o.wind->speed_kt);
    f.wind_from = o.wind->from_deg * kRadPerDeg;
  }
  f.heading_offset = o.heading_offset_deg * kRadPerDeg;
  if (o.sideslip_deg) f.sideslip = *o.sideslip_deg * kRadPerDeg;
  f.turn_rate = o.turn_rate_deg_per_s * kRadPerDeg;
  trim::validate(f);  // OptionError naming the option
  return f;
}

void apply_holds(const FlightSpec& spec, trim::HarmonicBalance& hb) {
  const Layout& L = hb.model().layout();
  for (const NamedValue& h : spec.holds) {
    const int xi = trim::input_index(L, h.name);
    if (xi < 0) throw OptionError("hold", "\"" + h.name + "\" is not a model input");
    if (!std::isfinite(h.value)) throw OptionError("hold", h.name + ": the value is not finite");
    // the shaft torque enters only the rotor-speed equation (eq. 54): without it a held torque
    // would change nothing (it was accepted and ignored)
    const auto& equations = hb.settings().selection.fixed_equations;
    if (xi == L.u() + kTorque && std::find(equations.begin(), equations.end(), kPsi) == equations.end())
      throw OptionError("hold", h.name +
                                    ": the torque acts only through the rotor-speed equation, which this trim does "
                                    "not have (the rotor_speed_dof option or the case's trim selection adds it)");
    try {
      hb.hold(xi, input_quantity(L, xi) == InputQuantity::kAngle ? h.value * kRadPerDeg : h.value);
    } catch (const InvalidInput& e) {  // the trim adjusts it, or it is the azimuth
      throw OptionError("hold", h.name + ": " + e.what());
    }
  }
}

}  // namespace rotorad::analysis
