#pragma once
// Standard open-loop tests of the four-wheel simulator alone: full-throttle launch, constant-
// radius skidpad and coast-down. Free of I/O; the command line writes the results.
//
// What drives the car (the skidpad's circle driver, the launch's traction control) sees it as a
// car's computer does: through the estimator of the vehicle file's sensors and delays (its noise
// as the file sets noise_enabled, seed kManeuverSensorSeed; EstimateFeed). The results are the
// plant's characterisation: computed from its true state.
#include <cstdint>
#include <functional>

#include "core/signals.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::sim {

/// The seed of the manoeuvres' sensor noise.
inline constexpr std::uint64_t kManeuverSensorSeed = 1;

/// Sits between the driver's wheel torque request and the motors, e.g. traction control:
/// (request_nm, estimate (measured wheel speeds, estimated velocities), dt_s) -> torque_nm.
using TorqueFilter = std::function<WheelArray(const WheelArray&, const VehicleState&, double)>;

class Car;
/// Sees the car after every 1 ms step of a manoeuvre (e.g. to log it): its true state, the
/// estimate the step's command was made from, and that command as sent (before the steering
/// link's delay). A manoeuvre that drives several runs (the skidpad) restarts the car's time at
/// each run.
using CarObserver = std::function<void(const Car&, const VehicleState& estimate, const ActuatorCommand& sent)>;

struct LaunchResult {
  bool reached_100_kmh = false;
  double time_0_100_kmh_s = 0.0;     ///< interpolated; the time limit when not reached
  double max_slip_ratio_1 = 0.0;     ///< largest slip ratio of any wheel during the run
  double max_slip_ratio_moving_1 = 0.0;  ///< the same once the car is above 5 m/s
  double distance_m = 0.0;           ///< travelled until 100 km/h (or the time limit)
  double max_ax_mps2 = 0.0;
  bool traction_control = false;
};

/// Full motor torque on all wheels from standstill until 100 km/h. traction_control, when
/// given, filters the request every 1 ms step.
LaunchResult runLaunch(const CarParams& params, const TorqueFilter& traction_control = {},
                       double time_limit_s = 6.0, const CarObserver& observe = {});

struct SkidpadOptions {
  double radius_m = 25.0;          ///< path radius to hold (left turn)
  double speed_start_mps = 12.0;
  double speed_ramp_mps2 = 0.25;   ///< quasi-static speed ramp used to find the limit
  double hold_s = 5.0;             ///< steady hold below the limit; the last 2 s are averaged
  double max_lateral_error_m = 0.5;///< losing the circle by more than this ends a run
};

struct SkidpadResult {
  double target_radius_m = 0.0;
  double radius_m = 0.0;              ///< measured mean path radius in the steady window
  double speed_mps = 0.0;             ///< mean resultant speed in the steady window
  double steady_ay_mps2 = 0.0;        ///< mean v_x r (centripetal acceleration, body frame)
  double path_ay_mps2 = 0.0;          ///< v^2 / measured radius
  double tyre_fy_over_mass_mps2 = 0.0;///< mean sum of body-frame tyre lateral forces / mass
  double limit_speed_mps = 0.0;       ///< where the speed ramp lost the circle
  double steering_rad = 0.0;          ///< mean road-wheel angle
  double sideslip_rad = 0.0;          ///< mean body sideslip atan(v_y / v_x)
  double max_lateral_error_m = 0.0;   ///< during the steady window
};

/// Holds a constant-radius circle (yaw-rate and path feedback on the steering, PI on speed),
/// ramps the speed until the circle is lost, then holds steady just below that speed.
SkidpadResult runSkidpad(const CarParams& params, const SkidpadOptions& options = {},
                         const CarObserver& observe = {});

struct CoastdownResult {
  double v0_mps = 0.0;
  double decel_at_v0_mps2 = 0.0;      ///< measured, from the time to pass v0 +- 0.1 m/s
  double expected_decel_mps2 = 0.0;   ///< (drag + rolling resistance) / equivalent mass
  double drag_at_v0_n = 0.0;
  double equivalent_mass_kg = 0.0;    ///< mass plus the wheels' I / r^2
};

/// Rolls straight with zero command from just above v0 and measures the deceleration at v0.
CoastdownResult runCoastdown(const CarParams& params, double v0_mps = 20.0, const CarObserver& observe = {});

/// (C_d v^2 + rolling resistance) / (m + 4 I_wheel / r^2).
double expectedCoastdownDecel_mps2(const CarParams& params, double v_mps);

}  // namespace codrive::sim
