// experiments: Experiments 1A, 1B and 2 (Chapter IV) re-run on the bundled demonstrations
// (data/demos/): generalization scores and stored features, coached push points, and the yo-yo
// sequence.
#pragma once

#include <string>
#include <vector>

#include "experiments/experiments.h"
#include "learning/demo_sets.h"
#include "teaching/teach.h"

namespace cogil {

// The bundled sets of data/demos, by folder name; InputError when one is missing.
const DemoSet& bundled_set(const std::vector<DemoSet>& sets, const std::string& name);
// The set's demonstrations as files named data/demos/<set>/NN.json (for provenance).
std::vector<DemonstrationFile> set_files(const DemoSet& set);

// 1A: Figs 53-56 / Tables 25-27 (scores and stored features of reaching and pushing, observed
// and coached), then "push the box to the left/right" at the four pushing locations, planned
// with the behaviors just learned.
ExperimentReport experiment_1a(const RobotModel& robot);

// 1B: Fig 63-64's Gaussian of the successful push points of a coaching session, the offsets
// learned from the bundled coaching sets, and a push planned at the learned point.
ExperimentReport experiment_1b(const RobotModel& robot);

// 2: the yo-yo: reaching learned (Exp 1), grasping added by hand, the demonstrated sequence
// segmented, reaching and grasping recognised, yo-yo motion learned; the graph's sequence for
// "play the yo-yo"; the DMP's yo-yo motion against each demonstration by DTW distance over path
// length (Table 17, criterion 2 %) and the cyclic yo-yo motions against their generalization
// (Table 18), beside the ratios Tables 17-18 print (data/experiments/printed.json).
ExperimentReport experiment_2(const RobotModel& robot);

}  // namespace cogil
