#include "dds/qos.hpp"

namespace codrive::dds {

const char* toString(Qos qos) {
  switch (qos) {
    case Qos::kSensorData: return "sensor_data";
    case Qos::kCommands: return "commands";
    case Qos::kLatched: return "latched";
  }
  return "?";
}

QosPtr makeQos(Qos qos) {
  QosPtr q(dds_create_qos());
  switch (qos) {
    case Qos::kSensorData:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      break;
    case Qos::kCommands:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 10);
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      break;
    case Qos::kLatched:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
  }
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q.get(), 1, &xcdr1);
  return q;
}

}  // namespace codrive::dds
