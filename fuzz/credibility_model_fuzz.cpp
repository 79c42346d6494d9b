// Fuzz target `credibility_model`: LoadCredibilityModel, the model file a scenario's
// `credibility.model` and a robot's own CredibilityOptions read; a model that loads must
// save and load again to the same weights.

#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "vireloc/credibility.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  auto model = LoadCredibilityModel(WriteScratch("credibility.json", file.data(), file.size()));
  if (!model.ok()) return;
  const std::string saved = WriteScratch("saved.json", nullptr, 0);
  if (!SaveCredibilityModel(saved, *model).ok()) Broken("a model that loaded does not save");
  auto again = LoadCredibilityModel(saved);
  if (!again.ok() || again->weights != model->weights)
    Broken("a model that loaded does not load to the same weights after Save");
}

}  // namespace vireloc::fuzz
