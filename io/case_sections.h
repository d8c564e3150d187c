// The readers of a case's tables, each filling its part of the parameters or settings and
// checking every key it reads (docs/case-format.md is the schema, in this order): io/case_file.cpp
// builds a Case from them. Internal to io/.
#pragma once

#include "core/case.h"
#include "io/toml_reader.h"

#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace rotorad::case_reader {

// A point given as { station, buttline, waterline }, and such a point as a named sub-table.
StationPoint read_station_point(const Table& t);
StationPoint read_point_table(const Table& parent, std::string_view k);

// One breakpoint array of angles in degrees (strictly increasing, within [lowest_deg, 180]) and
// the value arrays that go with it (each entry within +-kMaxTableMagnitude).
void read_table_group(const Table& t, std::string_view breakpoints, std::vector<double>& bp,
                      const std::vector<std::pair<std::string_view, std::vector<double>*>>& values,
                      double lowest_deg = -180.0);
// A bound on table values far beyond any aircraft's, so that a table can never hold a number the
// model's arithmetic overflows on (1e308 made a trim end with residual inf): a fuselage's force
// per dynamic pressure of 1e6 ft^2 is a flat plate a thousand feet square, its moment per
// dynamic pressure 1e6 ft^3 that plate's drag on a one-foot arm; coefficients are of order one.
inline constexpr double kMaxTableMagnitude = 1e6;

void read_rotor(const Table& t, RotorParameters& r);        // io/read_rotor.cpp
void read_fuselage(const Table& t, FuselageParameters& f);  // io/read_fuselage.cpp
void read_tail(const Table& t, HelicopterParameters& h);    // io/read_tail.cpp
void read_mixer(const Table& t, HelicopterParameters& h);   // io/read_mixer.cpp

// io/read_settings.cpp: the selections of the operation tables, which name DOFs, controls and
// states by the case's own sizes.
struct SelectionContext {
  int blade_count = 0;
  int tail_surfaces = 0;
  InflowModel inflow = InflowModel::kPittPeters;
};
Selection read_selection(const Table& t, const SelectionContext& ctx);
// Every operation but eval starts from a trim: a case without [trim], or one whose selection
// cannot make a trim, is refused here, by key.
void check_trim_selection(const Checker& c, const TrimSettings& t, bool present);
// An operation table ([trim], [linearization], [integration]) with its own keys `extra`.
template <typename... Extra>
std::optional<Table> operation_table(const Table& root, std::string_view k, Extra... extra) {
  const toml::node* n = root.find(k);
  if (!n) return std::nullopt;
  // Allowed keys: the operation's own settings and the selection keys.
  return root.sub(*n, root.key(k),
                  {"rotor_dofs", "fixed_dofs", "fixed_rate_dofs", "fixed_equations", "augmented", "blade_control_types",
                   "blade_control_components", "fixed_controls", extra...});
}
std::vector<BlockParameters> read_blocks(const Table& root);

}  // namespace rotorad::case_reader
