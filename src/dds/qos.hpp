#pragma once
// The QoS profiles of codrive's topics, as ROS 2 defines its profiles of the same names, so a
// ROS 2 node with the matching profile meets them.
#include <memory>

#include <dds/dds.h>

namespace codrive::dds {

enum class Qos {
  kSensorData,  ///< best effort, keep last 1, volatile: a newer sample replaces a lost one
  kCommands,    ///< reliable, keep last 10, volatile (ROS 2's default profile)
  kLatched,     ///< reliable, transient local, keep last 1: a late reader gets the last sample
};
const char* toString(Qos qos);

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

/// The profile's policies, for a writer and a reader alike. Data representation XCDR1 (plain
/// CDR), which ROS 2's Cyclone middleware reads and writes.
QosPtr makeQos(Qos qos);

}  // namespace codrive::dds
