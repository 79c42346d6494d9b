// LabelConfusion: which labels the simulated detector mixes up, and how often. A real
// detector's classification errors are not random: it calls a desk a table and a van a
// truck, and almost never a plant a car (Hoiem et al. 2012 count "confusion with
// similar objects" apart from confusion with dissimilar ones and with background for
// that reason; TIDE, Bolya et al. 2020, calls a box with the right place and the wrong
// class a classification error). So confusions live in groups of look-alike labels;
// a label in no group is never confused.
//
// A group {labels, rate}: an object whose label is in the group is, at reference
// conditions (a clear, well-lit, large object), reported as one of the group's other
// labels with probability `rate`, each of them equally likely. A label in several
// groups adds their rates. How much worse it gets with small, occluded or badly lit
// objects is the detector's business (SimulatedDetectorOptions), not this file's.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc::sim {

struct ConfusionGroup {
  std::vector<std::string> labels;  // at least two, distinct
  double rate = 0.0;                // in [0, 0.5]: P(reported as another label of the group)
};

// The default groups cover the labels of the shipped scenes (scenes/*.yaml) and the
// common furniture, vehicle and plant names of the Sweet Home 3D catalogues.
std::vector<ConfusionGroup> DefaultConfusionGroups();

// Range and shape checks; messages name the entry as "confusion[i].rate = ...".
// Every label's rates summed over its groups must stay <= 0.5: beyond that the
// detector would report a label more often wrong than right.
Status ValidateConfusionGroups(const std::vector<ConfusionGroup>& groups);

class LabelConfusion {
 public:
  LabelConfusion() = default;
  // `groups` must pass ValidateConfusionGroups.
  explicit LabelConfusion(const std::vector<ConfusionGroup>& groups);

  // The summed rate of `label` at reference conditions; 0 for a label in no group.
  double Rate(const std::string& label) const;
  // The label a confused detection of `label` reports, picked in proportion to the
  // groups' rates by the uniform draw `u` in (0, 1); `label` itself when it has no group.
  const std::string& Confuse(const std::string& label, double u) const;

 private:
  struct Alternative {
    std::string label;
    double rate = 0.0;  // this alternative's share of the true label's Rate
  };
  std::map<std::string, std::vector<Alternative>> alternatives_;
};

}  // namespace vireloc::sim
