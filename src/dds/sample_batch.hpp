#pragma once
// The samples a reader takes into, kept from take to take: Cyclone reuses a sample's sequence
// and string buffers when they are large enough, so a steady stream stops allocating. Their
// contents are freed with the batch.
#include <array>
#include <cstddef>

#include <dds/dds.h>

namespace codrive::dds {

template <class Dds, std::size_t N>
class SampleBatch {
 public:
  explicit SampleBatch(const dds_topic_descriptor_t* descriptor) : descriptor_(descriptor) {
    for (std::size_t i = 0; i < N; ++i) pointers_[i] = &samples_[i];
  }
  ~SampleBatch() {
    for (Dds& sample : samples_) dds_sample_free(&sample, descriptor_, DDS_FREE_CONTENTS);
  }
  SampleBatch(const SampleBatch&) = delete;
  SampleBatch& operator=(const SampleBatch&) = delete;

  static constexpr std::size_t size() { return N; }
  void** pointers() { return pointers_.data(); }
  dds_sample_info_t* infos() { return infos_.data(); }
  const Dds& sample(std::size_t i) const { return samples_[i]; }
  const dds_sample_info_t& info(std::size_t i) const { return infos_[i]; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  std::array<Dds, N> samples_{};  // zeroed: no buffers yet
  std::array<void*, N> pointers_{};
  std::array<dds_sample_info_t, N> infos_{};
};

}  // namespace codrive::dds
