// The quality `grasp` and `batch` report for a trial: the L1 wrench space with 8 cone edges
// (GraspIt!'s defaults), ε and (unless turned off) volume, from the contacts on the object in its
// own frame.
#pragma once

#include "graspsim/motion/grasp_trial.h"

namespace graspsim::cli {

inline constexpr int kTrialConeEdges = 8;

/// A hook for GraspTrialOptions::evaluate_quality grading grasps of world body `object`. A
/// problem the grasp layer refuses (an object without a max radius) is reported in the
/// quality's `problem`, never thrown: the hook runs on a batch's worker threads. Without
/// `volume` the quality comes from the support search (no hull). With `soft_fingers`, each
/// contact is a soft finger (reference §5.6) whose torsional friction limit comes from the
/// object's and the touching link's meshes (grasp::SoftFingerOptions' defaults: 5 N, 3 mm
/// layer, the bodies' <youngs> or 1.5e6 Pa).
motion::TrialQualityHook MakeTrialQualityHook(int object, bool volume = true,
                                              bool soft_fingers = false);

}  // namespace graspsim::cli
