#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/image_conversion.hpp"
#include "vireloc/vocabulary_training.hpp"

namespace vireloc {
namespace {

bool IsImageFile(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

// Keeps `keep` of `descriptors`, evenly spaced (deterministic, covers the whole image).
std::vector<OrbDescriptor> EvenSubset(const std::vector<OrbDescriptor>& descriptors,
                                      std::size_t keep) {
  if (descriptors.size() <= keep) return descriptors;
  std::vector<OrbDescriptor> subset;
  subset.reserve(keep);
  for (std::size_t i = 0; i < keep; ++i) subset.push_back(descriptors[i * descriptors.size() / keep]);
  return subset;
}

}  // namespace

Result<std::vector<std::string>> ListImageFiles(const std::vector<std::string>& folders) {
  std::vector<std::string> files;
  for (const std::string& folder : folders) {
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error)) {
      return Status::Error(folder + ": not a readable folder of training images");
    }
    for (auto it = std::filesystem::recursive_directory_iterator(folder, error);
         !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
      if (it->is_regular_file(error) && IsImageFile(it->path())) files.push_back(it->path().string());
    }
    if (error) return Status::Error(folder + ": cannot list: " + error.message());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Result<Vocabulary> TrainVocabularyFromImages(const std::vector<std::string>& image_files,
                                             const ImageTrainingOptions& options,
                                             std::uint64_t seed, ImageTrainingReport* report) {
  if (Status s = ValidateVocabularyOptions(options.vocabulary); !s.ok()) return s;
  if (Status s = ValidateOrbOptions(options.orb); !s.ok()) return s;
  if (options.max_image_side_px <= 0 || options.max_descriptors == 0) {
    return Status::Error("training: max_image_side_px and max_descriptors must be > 0");
  }
  ImageTrainingReport local;
  std::vector<std::vector<OrbDescriptor>> images;
  for (const std::string& file : image_files) {
    cv::Mat image;
    try {
      image = cv::imread(file, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {  // too many pixels, a decoder's refusal: unreadable
    }
    if (image.empty()) {
      ++local.images_unreadable;
      continue;
    }
    const double scale = double(options.max_image_side_px) / std::max(image.cols, image.rows);
    if (scale < 1.0) cv::resize(image, image, cv::Size(), scale, scale, cv::INTER_AREA);
    Result<OrbFeatures> features = ExtractOrbFeatures(internal::ViewOf(image), options.orb);
    if (!features.ok()) return Status::Error(file + ": " + features.message());
    if (features->descriptors.empty()) continue;
    local.descriptors_extracted += features->descriptors.size();
    images.push_back(std::move(features->descriptors));
    ++local.images_used;
  }
  if (images.empty()) return Status::Error("training: none of the " +
                                           std::to_string(image_files.size()) +
                                           " image files gave ORB features");
  // Cap the total by keeping the same share of every image.
  const double share = std::min(1.0, double(options.max_descriptors) / double(local.descriptors_extracted));
  for (auto& descriptors : images) {
    const auto keep = static_cast<std::size_t>(std::max(1.0, descriptors.size() * share));
    descriptors = EvenSubset(descriptors, keep);
    local.descriptors_used += descriptors.size();
  }
  if (report) *report = local;
  return Vocabulary::Train(images, options.vocabulary, seed);
}

}  // namespace vireloc
