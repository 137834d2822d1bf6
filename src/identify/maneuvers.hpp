#pragma once
// Identification manoeuvres, as a team drives them on a test day, on any Plant. Each returns
// the log of one run (200 Hz). Deterministic and free of I/O.
//  - ramp steer at 10, 14 and 18 m/s: speed held, the steering ramped slowly until the car
//    saturates its tyres (it spins or runs wide) -> the tyre curves up to and past the peak, at
//    three downforce levels (D and the lift coefficient apart);
//  - sine steer (chirp 0.5 to 2.5 Hz) at 14 m/s: yaw transients -> the yaw inertia;
//  - full acceleration from 3 m/s and a coast-down from 28 m/s -> drag and rolling resistance;
//  - held back for validation: a slalom at 12 m/s with larger steering, not used in the fit.
#include <vector>

#include "identify/log_sample.hpp"
#include "identify/plant.hpp"

namespace codrive::identify {

DriveLog driveRampSteer(Plant& plant, double speed_mps);
DriveLog driveSineSteer(Plant& plant, double speed_mps);
DriveLog driveFullAcceleration(Plant& plant);
DriveLog driveCoastDown(Plant& plant);
DriveLog driveSlalom(Plant& plant);

/// The fit set: three ramp steers, the sine steer, full acceleration, coast-down.
std::vector<DriveLog> driveFitManeuvers(Plant& plant);
/// The held-back validation manoeuvre (the slalom).
DriveLog driveValidationManeuver(Plant& plant);

}  // namespace codrive::identify
