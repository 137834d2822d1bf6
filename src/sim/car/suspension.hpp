#pragma once
// Wheel loads from a sprung mass that rolls and pitches on the suspension.
//
// The chassis mass m splits into the unsprung mass m_u (four corners, its CoG at the wheel
// centre) and the sprung mass m_s = m - m_u, whose CoG height h_s follows from the car's CoG
// height h: m h = m_s h_s + m_u R. The sprung mass rolls about the axis through the two roll
// centres and pitches about the pitch centre (small angles, no heave):
//   I_roll  phi''   = m_s a_y (h_s - h_ra)                          - k_phi phi     - c_phi phi'
//   I_pitch theta'' = -m_s a_x (h_s - h_pc) - F_drag (h - h_pc)      - k_theta theta - c_theta theta'
// (phi > 0: right side down, theta > 0: nose down; I about the roll/pitch axis; a = tyre forces
// less drag over m; the drag acts at the car's CoG height). Each axle carries its share of the
// suspension's roll moment (by roll stiffness, dampers alike) over its track, plus the geometric
// part of its sprung lateral force through its roll centre and the direct part of its unsprung
// mass; the pitch moment, the geometric part through the pitch centre and the unsprung part
// shift load between the axles over the wheelbase. In a steady state this is the textbook
// h / track F_y per axle share and h / wheelbase F_x.
//
// Loads never go negative: when one wheel would lift, the car stands on three wheels (the
// statically determinate case), the other three carry the total, the roll and the pitch moment;
// beyond that the negative loads are cut and the rest scaled. The sum is always weight plus
// downforce. Integration: linearly implicit (backward Euler) spring-damper, stable at any step.
#include "core/signals.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::sim {

/// Body-frame forces that load the suspension.
struct SuspensionLoad {
  double tyre_fx_sum_n = 0.0;
  double tyre_fy_sum_n = 0.0;
  double drag_n = 0.0;
  double downforce_n = 0.0;
};

class Suspension {
 public:
  explicit Suspension(const CarParams& params);

  /// Rests in the steady state of `load` (angles at equilibrium, rates zero).
  void reset(const SuspensionLoad& load);
  /// Advances roll and pitch by h_s under `load` (held over the step).
  void step(const SuspensionLoad& load, double h_s);

  /// Wheel loads for the current roll/pitch state under `load`.
  WheelArray wheelLoads_n(const SuspensionLoad& load) const;
  /// Wheel loads once roll and pitch have settled under `load`.
  WheelArray steadyWheelLoads_n(const SuspensionLoad& load) const;

  double roll_rad() const { return roll_rad_; }
  double rollRate_radps() const { return roll_rate_radps_; }
  double pitch_rad() const { return pitch_rad_; }
  double pitchRate_radps() const { return pitch_rate_radps_; }

  double sprungMass_kg() const { return sprung_mass_kg_; }
  double sprungCogHeight_m() const { return sprung_cog_height_m_; }
  double rollStiffness_nmprad() const { return roll_k_; }
  double pitchStiffness_nmprad() const { return pitch_k_; }
  /// Natural frequencies of the undamped roll and pitch modes.
  double rollFrequency_hz() const;
  double pitchFrequency_hz() const;
  /// Steady roll and pitch angles under `load`.
  double steadyRoll_rad(const SuspensionLoad& load) const { return rollMoment_nm(load) / roll_k_; }
  double steadyPitch_rad(const SuspensionLoad& load) const { return pitchMoment_nm(load) / pitch_k_; }

 private:
  double rollMoment_nm(const SuspensionLoad& load) const;
  double pitchMoment_nm(const SuspensionLoad& load) const;
  WheelArray loads_n(const SuspensionLoad& load, double roll_susp_nm, double pitch_susp_nm) const;

  CarParams p_;
  double sprung_mass_kg_;
  double sprung_cog_height_m_;
  double roll_arm_m_;         ///< h_s - roll-axis height under the sprung CoG
  double roll_inertia_kgm2_;  ///< about the roll axis
  double pitch_inertia_kgm2_; ///< about the pitch axis
  double roll_k_;
  double roll_c_;
  double roll_share_front_1_;
  double pitch_k_;
  double pitch_c_;
  double roll_rad_ = 0.0;
  double roll_rate_radps_ = 0.0;
  double pitch_rad_ = 0.0;
  double pitch_rate_radps_ = 0.0;
};

/// Makes loads non-negative without changing their sum: one lifted wheel is carried by the
/// warp mode (sum, roll and pitch moment unchanged); more than that cuts and scales.
/// track_ratio_1 = front track / rear track.
void redistributeLiftedWheels(WheelArray& fz_n, double track_ratio_1);

}  // namespace codrive::sim
