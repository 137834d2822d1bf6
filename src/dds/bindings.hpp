#pragma once
// Every codrive message's DDS binding (DdsType<T>): include this, or the one a program needs.
#include "dds/actuators_binding.hpp"
#include "dds/mission_binding.hpp"
#include "dds/state_binding.hpp"
#include "dds/targets_binding.hpp"
