// What a solved (or failed) trim amounts to, typed: per-group residual norms, the controls as
// blade angles and, with a mixer, as stick positions, the attitude and air data, the inflow,
// main- and tail-rotor thrust, torque and power over the revolution, the blade harmonics, and
// every unknown by name. io/trim_json.h writes it; `rotorad trim` prints it.
#pragma once

#include "trim/harmonic_balance.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rotorad::trim {

struct TrimControl {
  std::string name;
  double value = 0.0;  // rad for angles, else the case's units
  bool angle = false;
};

struct StickPosition {
  std::string name;      // the mixer's input (collective, longitudinal, lateral, pedal)
  double percent = 0.0;  // of travel
  double inches = 0.0;
  double travel_in = 0.0;
  bool within_travel = true;
};

struct TrimAttitude {
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
};

struct TrimAirData {
  double airspeed = 0.0;  // case units
  double angle_of_attack_deg = 0.0, sideslip_deg = 0.0, advance_ratio = 0.0;
};

struct TrimInflow {
  double lambda_0 = 0.0, lambda_1s = 0.0, lambda_1c = 0.0;
};

struct TrimPower {  // revolution averages, case units
  double main_rotor_thrust = 0.0, main_rotor_torque = 0.0, main_rotor = 0.0;
  double tail_rotor_thrust = 0.0, tail_rotor_torque = 0.0, tail_rotor = 0.0;
  double total = 0.0, thrust_coefficient = 0.0;
};

// What a trim point means (the verdict on it is TrimRun::status, trim/trim_run.h).
struct TrimSummary {
  bool tail_rotor_converged = true;  // every tail-rotor solve over the revolution
  bool residual_finite = true;
  // Every number below is finite; the first one that is not is named in message (a result with an
  // infinite stick position or power is never a good result).
  bool numbers_finite = true;
  std::string message;
  std::vector<std::pair<std::string, double>> residual_norms;  // per equation group
  std::vector<std::string> unsatisfied_equations;              // |F_i| > tolerance (or not finite)
  // Empty when the solver returned no point (result.V empty).
  std::vector<TrimControl> controls;
  std::vector<std::pair<std::string, double>> harmonics;
  std::vector<StickPosition> pilot_controls;  // empty without a mixer
  TrimAttitude attitude;
  TrimAirData air_data;
  std::optional<TrimInflow> inflow;  // with the three-state inflow
  TrimPower power;
  // Surfaces flying their incidence schedule: the total incidence a_y + i_TS the trim used, deg.
  std::vector<std::pair<std::string, double>> scheduled_incidence_deg;
};

TrimSummary summarize(const HarmonicBalance& hb, const TrimResult& result, double tolerance);

// The reported outputs of the unknowns V by name, the summary's numbers in one list: stick
// positions (<input>_percent), roll_deg, pitch_deg, yaw_deg, angle_of_attack_deg, sideslip_deg,
// main_rotor_thrust, main_rotor_power, tail_rotor_thrust, tail_rotor_power, total_power,
// thrust_coefficient and, with the three-state inflow, lambda_0, lambda_1s, lambda_1c. No
// residual is evaluated (V need not be a trim).
std::vector<std::pair<std::string, double>> reported_outputs(const HarmonicBalance& hb, const Eigen::VectorXd& V);
// Their derivatives along tangents, exactly, in the same order (one column per tangent; names:
// the list's names): tangent k moves V by dV.col(k) and, when hb's model is a seeded copy
// (ad/parameter_seeding.h), coefficient k by 1. At most kSeedDirections tangents: one revolution
// of evaluations in SeedScalar.
Eigen::MatrixXd reported_output_tangents(const HarmonicBalance& hb, const Eigen::VectorXd& V, const Eigen::MatrixXd& dV,
                                         std::vector<std::string>* names = nullptr);

}  // namespace rotorad::trim
