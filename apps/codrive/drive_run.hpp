#pragma once
// codrive drive: the car's computer on the wall clock (MPC-Curv, the mission and the safety
// layer; the LLC, the motor controller and the actuator output; or one of the two halves), on
// DDS: the estimate in, the actuator commands out, the mission's go and stop in, its state out.
#include <CLI/CLI.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "car_process.hpp"
#include "loop/car_messages.hpp"
#include "race_run.hpp"

namespace codrive::app {

struct DriveOptions {
  RunOptions run;
  CarProcessOptions process;
  std::string stack = "full";
  std::string roles = "planner,controller";
  sim::ActuatorProfile profile = sim::ActuatorProfile::kWheelTorques;
  std::string go = "auto";  ///< auto: drive as soon as an estimate has come; topic: on the mission topic's go
  double wait_s = 60.0;     ///< for the estimate and the go
  std::string out;
};

void addDriveOptions(CLI::App* sub, DriveOptions& o);
/// Waits for the car and the go, drives the mission; writes DIR/summary.json; returns it.
nlohmann::json drive(const DriveOptions& o);

}  // namespace codrive::app
