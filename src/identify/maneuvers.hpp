#pragma once
// Identification manoeuvres, as a team drives them on a test day, on any Plant. Each returns
// the log of one run (200 Hz). Deterministic and free of I/O.
//  - ramp steer at 10, 14 and 18 m/s: speed held, the steering ramped slowly until the car
//    saturates its tyres (it spins or runs wide) -> the tyre curves up to and past the peak, at
//    three downforce levels (D and the lift coefficient apart);
//  - sine steer (chirp 0.5 to 2.5 Hz) at 14 m/s: yaw transients -> the yaw inertia;
//  - full acceleration from 3 m/s and a coast-down from 28 m/s -> drag and rolling resistance;
//  - held back for validation: a slalom at 15 m/s, 0.15 rad at 0.5 Hz, close to the grip limit
//    (about 17 m/s^2 on the bundled car), at a speed none of the fit manoeuvres drives.
#include <vector>

#include "identify/log_sample.hpp"
#include "identify/plant.hpp"

namespace codrive::identify {

DriveLog driveRampSteer(Plant& plant, double speed_mps);
DriveLog driveSineSteer(Plant& plant, double speed_mps);
DriveLog driveFullAcceleration(Plant& plant);
DriveLog driveCoastDown(Plant& plant);
/// Sine steer of the given amplitude and frequency at a held speed (amplitude fading in over 1 s).
DriveLog driveSlalom(Plant& plant, double speed_mps, double amplitude_rad, double f_hz);

/// The fit set: three ramp steers, the sine steer, full acceleration, coast-down.
std::vector<DriveLog> driveFitManeuvers(Plant& plant);
/// The held-back validation manoeuvre (the slalom at 15 m/s).
DriveLog driveValidationManeuver(Plant& plant);

}  // namespace codrive::identify
