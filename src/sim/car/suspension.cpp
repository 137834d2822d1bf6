#include "sim/car/suspension.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

}  // namespace

Suspension::Suspension(const CarParams& params) : p_(params) {
  const ChassisParams& c = p_.chassis;
  const SuspensionParams& s = p_.suspension;
  sprung_mass_kg_ = c.mass_kg - s.unsprung_mass_kg;
  sprung_cog_height_m_ =
      (c.mass_kg * c.cog_height_m - s.unsprung_mass_kg * p_.wheels.radius_m) / sprung_mass_kg_;
  const double l = c.wheelbase_m();
  const double roll_axis_m =
      s.roll_centre_height_front_m + (s.roll_centre_height_rear_m - s.roll_centre_height_front_m) * c.lf_m / l;
  roll_arm_m_ = sprung_cog_height_m_ - roll_axis_m;
  const double pitch_arm_m = sprung_cog_height_m_ - s.pitch_centre_height_m;
  roll_inertia_kgm2_ = s.roll_inertia_kgm2 + sprung_mass_kg_ * roll_arm_m_ * roll_arm_m_;
  pitch_inertia_kgm2_ = s.pitch_inertia_kgm2 + sprung_mass_kg_ * pitch_arm_m * pitch_arm_m;
  const double k_front = s.roll_stiffness_front_nm_per_deg / kRadPerDeg;
  const double k_rear = s.roll_stiffness_rear_nm_per_deg / kRadPerDeg;
  roll_k_ = k_front + k_rear;
  roll_share_front_1_ = k_front / roll_k_;
  roll_c_ = 2.0 * s.roll_damping_ratio_1 * std::sqrt(roll_k_ * roll_inertia_kgm2_);
  pitch_k_ = s.pitch_stiffness_nm_per_deg / kRadPerDeg;
  pitch_c_ = 2.0 * s.pitch_damping_ratio_1 * std::sqrt(pitch_k_ * pitch_inertia_kgm2_);
}

double Suspension::rollFrequency_hz() const {
  return std::sqrt(roll_k_ / roll_inertia_kgm2_) / (2.0 * kPi);
}

double Suspension::pitchFrequency_hz() const {
  return std::sqrt(pitch_k_ / pitch_inertia_kgm2_) / (2.0 * kPi);
}

double Suspension::rollMoment_nm(const SuspensionLoad& load) const {
  const double ay = load.tyre_fy_sum_n / p_.chassis.mass_kg;
  return sprung_mass_kg_ * ay * roll_arm_m_;
}

double Suspension::pitchMoment_nm(const SuspensionLoad& load) const {
  const double ax = (load.tyre_fx_sum_n - load.drag_n) / p_.chassis.mass_kg;
  const double hpc = p_.suspension.pitch_centre_height_m;
  return -sprung_mass_kg_ * ax * (sprung_cog_height_m_ - hpc) -
         load.drag_n * (p_.chassis.cog_height_m - hpc);
}

void Suspension::reset(const SuspensionLoad& load) {
  roll_rad_ = steadyRoll_rad(load);
  pitch_rad_ = steadyPitch_rad(load);
  roll_rate_radps_ = 0.0;
  pitch_rate_radps_ = 0.0;
}

void Suspension::step(const SuspensionLoad& load, double h_s) {
  // Backward Euler of I x'' = M - k x - c x': unconditionally stable, exact steady state.
  auto advance = [h_s](double& x, double& v, double moment, double k, double c, double inertia) {
    v = (v + h_s * (moment - k * x) / inertia) / (1.0 + h_s * (c + h_s * k) / inertia);
    x += h_s * v;
  };
  advance(roll_rad_, roll_rate_radps_, rollMoment_nm(load), roll_k_, roll_c_, roll_inertia_kgm2_);
  advance(pitch_rad_, pitch_rate_radps_, pitchMoment_nm(load), pitch_k_, pitch_c_,
          pitch_inertia_kgm2_);
}

WheelArray Suspension::wheelLoads_n(const SuspensionLoad& load) const {
  return loads_n(load, roll_k_ * roll_rad_ + roll_c_ * roll_rate_radps_,
                 pitch_k_ * pitch_rad_ + pitch_c_ * pitch_rate_radps_);
}

WheelArray Suspension::steadyWheelLoads_n(const SuspensionLoad& load) const {
  return loads_n(load, rollMoment_nm(load), pitchMoment_nm(load));
}

WheelArray Suspension::loads_n(const SuspensionLoad& load, double roll_susp_nm,
                               double pitch_susp_nm) const {
  const ChassisParams& c = p_.chassis;
  const SuspensionParams& s = p_.suspension;
  const double l = c.wheelbase_m();
  const double weight_n = c.mass_kg * CarParams::kGravity_mps2;
  const double balance = p_.aero.balance_front_1;
  const double front_n = 0.5 * (weight_n * c.lr_m / l + balance * load.downforce_n);
  const double rear_n = 0.5 * (weight_n * c.lf_m / l + (1.0 - balance) * load.downforce_n);

  const double ay = load.tyre_fy_sum_n / c.mass_kg;
  const double ax = (load.tyre_fx_sum_n - load.drag_n) / c.mass_kg;
  const double unsprung_axle_kg = 0.5 * s.unsprung_mass_kg;
  const double radius_m = p_.wheels.radius_m;
  // Lateral: suspension moment share + sprung force through the roll centre + unsprung part.
  const double lat_front_n =
      (roll_share_front_1_ * roll_susp_nm +
       sprung_mass_kg_ * ay * (c.lr_m / l) * s.roll_centre_height_front_m +
       unsprung_axle_kg * ay * radius_m) / c.track_front_m;
  const double lat_rear_n =
      ((1.0 - roll_share_front_1_) * roll_susp_nm +
       sprung_mass_kg_ * ay * (c.lf_m / l) * s.roll_centre_height_rear_m +
       unsprung_axle_kg * ay * radius_m) / c.track_rear_m;
  // Longitudinal, onto the front axle: pitch moment + the sprung mass's inertia and drag through
  // the pitch centre + unsprung part, over the wheelbase.
  const double long_front_n =
      0.5 * (pitch_susp_nm - (sprung_mass_kg_ * ax + load.drag_n) * s.pitch_centre_height_m -
             s.unsprung_mass_kg * ax * radius_m) / l;
  WheelArray fz{front_n + long_front_n - lat_front_n, front_n + long_front_n + lat_front_n,
                rear_n - long_front_n - lat_rear_n, rear_n - long_front_n + lat_rear_n};
  redistributeLiftedWheels(fz, c.track_front_m / c.track_rear_m);
  return fz;
}

void redistributeLiftedWheels(WheelArray& fz_n, double track_ratio_1) {
  int lifted = -1;
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    if (fz_n[i] < 0.0) {
      lifted = i;
      ++count;
    }
  }
  if (count == 0) return;
  if (count == 1) {
    // Warp mode: zero sum, zero roll and pitch moment for tracks t_f, t_r.
    const double warp[4] = {1.0, -1.0, -track_ratio_1, track_ratio_1};
    const double lambda = -fz_n[lifted] / warp[lifted];
    WheelArray moved = fz_n;
    bool ok = true;
    for (int i = 0; i < 4; ++i) {
      moved[i] = i == lifted ? 0.0 : fz_n[i] + lambda * warp[i];
      ok = ok && moved[i] >= 0.0;
    }
    if (ok) {
      fz_n = moved;
      return;
    }
  }
  // Tipping over: keep the sum, lose the moments.
  double total = 0.0;
  double positive = 0.0;
  for (double f : fz_n) {
    total += f;
    positive += std::max(f, 0.0);
  }
  const double scale = positive > 0.0 ? std::max(total, 0.0) / positive : 0.0;
  for (double& f : fz_n) f = std::max(f, 0.0) * scale;
}

}  // namespace codrive::sim
