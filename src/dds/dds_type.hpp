#pragma once
// How a codrive message travels as a DDS type. DdsType<T> binds the codrive type T to the C type
// generated from msg/codrive_msgs, its topic descriptor, its topic's default name and QoS, and
// the conversions both ways; one specialisation per message (state_binding.hpp, ...), so that
// DdsSender<T> and DdsSubscription<T> need nothing but T. Each specialisation has:
//
//   using type = ...;                        the generated C struct (codrive_msgs_msg_dds__Name_)
//   struct Scratch {...};                    what toDds needs beyond the value (a sender keeps one)
//   static constexpr const char* kTopic;     the topic's default name ("state": rt/codrive/state)
//   static constexpr Qos kQos;               its QoS profile
//   static const dds_topic_descriptor_t* descriptor();
//   static void toDds(const T&, const StampClock&, Scratch&, type& out);
//       out points into the value and the scratch (sequences are not copied): valid while both
//       are and unchanged; for dds_write, which only reads it
//   static bool fromDds(const type& in, const StampClock&, T& out);
//       false when the sample is no T (a bad stamp or enumerator, sequences of unequal length);
//       out is then partly written. Vectors are assigned, so a reused out stops allocating once
//       its vectors are large enough.
#include "dds/qos.hpp"
#include "dds/stamp_clock.hpp"

namespace codrive::dds {

template <class T>
struct DdsType;

}  // namespace codrive::dds
