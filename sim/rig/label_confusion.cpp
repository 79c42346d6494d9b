#include "sim/rig/label_confusion.hpp"

#include <set>
#include <sstream>

namespace vireloc::sim {

std::vector<ConfusionGroup> DefaultConfusionGroups() {
  // Rates are estimates for a COCO-style detector fine-tuned on these classes, not
  // measured figures: a few per cent for look-alike furniture and vehicles, more
  // where the shapes are nearly the same (a desk and a table, a fridge and a vending
  // machine, a cabinet and a wardrobe or bookcase).
  return {
      {{"desk", "table"}, 0.08},
      {{"table", "coffee_table"}, 0.04},
      {{"chair", "armchair", "stool"}, 0.05},
      {{"sofa", "armchair", "bench"}, 0.05},
      {{"bed", "sofa"}, 0.03},
      {{"cabinet", "wardrobe", "bookcase", "shelf"}, 0.08},
      {{"cabinet", "fridge"}, 0.03},
      {{"fridge", "vending_machine"}, 0.08},
      {{"water_cooler", "fridge"}, 0.03},
      {{"trash_can", "recycling_bin"}, 0.05},
      {{"whiteboard", "tv", "monitor", "picture"}, 0.05},
      {{"door", "wardrobe"}, 0.04},
      {{"plant", "tree"}, 0.05},
      {{"car", "van", "truck"}, 0.06},
      {{"truck", "forklift"}, 0.04},
  };
}

Status ValidateConfusionGroups(const std::vector<ConfusionGroup>& groups) {
  std::map<std::string, double> totals;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const ConfusionGroup& group = groups[g];
    const std::string entry = "confusion[" + std::to_string(g) + "]";
    if (!(group.rate >= 0.0 && group.rate <= 0.5)) {
      std::ostringstream m;
      m << entry << ".rate = " << group.rate << ": must be in [0, 0.5]";
      return Status::Error(m.str());
    }
    const std::set<std::string> distinct(group.labels.begin(), group.labels.end());
    if (group.labels.size() < 2 || distinct.size() != group.labels.size() || distinct.count("")) {
      return Status::Error(entry + ".labels: must be at least two distinct, non-empty labels");
    }
    for (const std::string& label : group.labels) totals[label] += group.rate;
  }
  for (const auto& [label, total] : totals) {
    if (total > 0.5 + 1e-12) {
      std::ostringstream m;
      m << "confusion: label '" << label << "' sums to rate " << total
        << " over its groups: must be <= 0.5";
      return Status::Error(m.str());
    }
  }
  return Status::Ok();
}

LabelConfusion::LabelConfusion(const std::vector<ConfusionGroup>& groups) {
  for (const ConfusionGroup& group : groups) {
    if (group.rate <= 0.0) continue;
    const double share = group.rate / static_cast<double>(group.labels.size() - 1);
    for (const std::string& label : group.labels) {
      for (const std::string& other : group.labels) {
        if (other != label) alternatives_[label].push_back(Alternative{other, share});
      }
    }
  }
}

double LabelConfusion::Rate(const std::string& label) const {
  const auto it = alternatives_.find(label);
  if (it == alternatives_.end()) return 0.0;
  double total = 0.0;
  for (const Alternative& a : it->second) total += a.rate;
  return total;
}

const std::string& LabelConfusion::Confuse(const std::string& label, double u) const {
  const auto it = alternatives_.find(label);
  if (it == alternatives_.end()) return label;
  double remaining = u * Rate(label);
  for (const Alternative& a : it->second) {
    if (remaining < a.rate) return a.label;
    remaining -= a.rate;
  }
  return it->second.back().label;  // u at the very top of (0, 1), rounding
}

}  // namespace vireloc::sim
