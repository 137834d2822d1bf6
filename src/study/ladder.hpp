#pragma once
// The ladder table of a study (study.json `ladder`): each stack against the study's reference
// stack (the paper's baseline) and against the rung below it, on the same cars. A pair is one
// car driven by both stacks; every difference is a paired mean with its 95 % interval (Student's
// t over the pairs), so a car both stacks find hard counts for neither.
//   completion_diff_1   completed (1) or not (0), this stack less the other, over every car
//   best_lap_diff_s     best flying lap, this stack less the other, over cars both completed
//   gap_share_closed_1  (other - this) / (other - this stack's TRO lap), the share of the gap
//                       between the reference and the stack's own bound it closes: the paper's
//                       figure (full stack 19.9 s, baseline 22.1 s, TRO 18.0 s: 54 %); its
//                       interval is the best-lap difference's over the same mean gap
#include <string>

#include <nlohmann/json.hpp>

namespace codrive::study {

/// runs: study.json's runs; stacks: names in ladder order; tro: TRO lap per stack name. The
/// reference is "baseline" when listed, else the first stack.
nlohmann::json ladderTable(const nlohmann::json& runs, const std::vector<std::string>& stacks, const nlohmann::json& tro);

}  // namespace codrive::study
