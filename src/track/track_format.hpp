#pragma once
// Which of the supported track formats a file holds, judged by its content.
#include "track/text_input.hpp"

namespace codrive::track {

enum class TrackFormat { kCentreLineCsv, kConeCsv, kConeYaml };

/// InputError naming the first meaningful line when it fits none of the formats.
TrackFormat detectTrackFormat(const TextFile& file);

}  // namespace codrive::track
