#pragma once
// Identification manoeuvres, as a team drives them on a test day, on any Plant; the drivers
// steer by the car's estimate. Each returns the log of one run as the car records it (200 Hz
// unless asked otherwise). Deterministic and free of I/O.
//  - ramp steer at 10, 14, 18 and 22 m/s: speed held, the steering ramped slowly until the car
//    saturates its tyres (it spins or runs wide) -> the tyre curves up to and past the peak, at
//    four downforce levels (D and the lift coefficient apart);
//  - the same at 10, 14 and 18 m/s with a torque-vectoring yaw moment growing with the
//    steering, so the rear axle saturates first (an understeering car's rear never does in a
//    plain ramp steer, and without it the rear curve is not identified);
//  - sine steer (chirp 0.5 to 2.5 Hz) at 14 m/s: yaw transients -> the yaw inertia;
//  - full acceleration from 3 m/s and a coast-down from 28 m/s -> drag and rolling resistance;
//  - held back for validation: a slalom at 15 m/s, 0.15 rad at 0.5 Hz, close to the grip limit
//    (about 17 m/s^2 on the bundled car), at a speed none of the fit manoeuvres drives.
#include <vector>

#include "identify/log_sample.hpp"
#include "identify/plant.hpp"

namespace codrive::identify {

/// The logger's rate: that of codrive simulate's log (the plant and the drivers run at 1 kHz).
inline constexpr double kLogRate_hz = 200.0;

DriveLog driveRampSteer(Plant& plant, double speed_mps, double log_rate_hz = kLogRate_hz);
/// The ramp steer with a torque-vectoring yaw moment growing with the steering, so the rear axle
/// saturates first (an understeering car's rear never does in a plain ramp steer).
DriveLog driveYawMomentRampSteer(Plant& plant, double speed_mps, double log_rate_hz = kLogRate_hz);
DriveLog driveSineSteer(Plant& plant, double speed_mps, double log_rate_hz = kLogRate_hz);
DriveLog driveFullAcceleration(Plant& plant, double log_rate_hz = kLogRate_hz);
DriveLog driveCoastDown(Plant& plant, double log_rate_hz = kLogRate_hz);
/// Sine steer of the given amplitude and frequency at a held speed (amplitude fading in over 1 s).
DriveLog driveSlalom(Plant& plant, double speed_mps, double amplitude_rad, double f_hz,
                     double log_rate_hz = kLogRate_hz);

/// The fit set: three ramp steers, the yaw-moment ramp steer, the sine steer, full acceleration, coast-down.
std::vector<DriveLog> driveFitManeuvers(Plant& plant, double log_rate_hz = kLogRate_hz);
/// The held-back validation manoeuvre (the slalom at 15 m/s).
DriveLog driveValidationManeuver(Plant& plant, double log_rate_hz = kLogRate_hz);

}  // namespace codrive::identify
