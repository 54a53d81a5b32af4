// The retargeted reference clip as a GaitTrial, with joint moments by inverse dynamics: what
// `exoguard validate` checks until a walking policy is shipped.
#pragma once

#include "model/reference_motion.h"
#include "validation/gait_trial.h"

namespace exoguard::validation {

/// Samples `cycles` loops of the clip at the 2 ms control interval on a model without an exo.
GaitTrial makeClipGaitTrial(const model::HumanExoSystem& system, const model::ReferenceMotion& clip,
                                        int cycles = 3);

}  // namespace exoguard::validation
