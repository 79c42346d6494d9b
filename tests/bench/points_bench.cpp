// Point-feature benchmarks (issue 3): vocabulary load, BoW transform, inverted-index
// query at 1,000 and 10,000 keyframes, whole relocalization vs brute force over
// every keyframe (same run), and the memory of a 10,000-keyframe map.
//
// Keyframes are made from real ORB features of real photographs (views along
// wallpapers, see tests/sdk/map/photo_walk.hpp); the 10,000 keyframes are those
// features with seeded bit noise (as a second pass past the same place gives),
// so word statistics stay realistic. Progress on stderr, one JSON object per line.
#include <time.h>

#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "map/keyframe_database.hpp"
#include "../sdk/map/photo_walk.hpp"
#include "vireloc/point_relocalizer.hpp"
#include "vireloc/visual_map.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc {
namespace {

// Median CPU time of this thread per call, in ms: on a shared machine the wall time
// also counts the time other processes hold the core, CPU time does not.
double MedianCpuMs(int repeats, const std::function<void()>& fn) {
  std::vector<double> samples;
  for (int i = 0; i < repeats; ++i) {
    timespec a{}, b{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    fn();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    samples.push_back((b.tv_sec - a.tv_sec) * 1e3 + (b.tv_nsec - a.tv_nsec) * 1e-6);
  }
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

std::string Cpu(double ms, double scale = 1.0) { return "\"cpu\": " + std::to_string(ms * scale); }

double ResidentMb() {
  long pages = 0, resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  std::fclose(f);
  return resident * 4096.0 / (1024.0 * 1024.0);
}

struct Place {
  cv::Mat view;
  cv::Mat query;  // same place, turned 5 deg, 5% closer, darker
  OrbFeatures features;
};

std::vector<Place> RealPlaces() {
  std::vector<Place> places;
  for (const char* photo : {"Path", "SafeLanding", "ColdRipple", "BytheWater"}) {
    const testing::PhotoWalk walk(photo);
    for (double x = 0; x <= walk.length_m(); x += 0.4) {
      Place place;
      place.view = walk.ViewAt(x);
      place.query = walk.ViewAt(x + 0.1, {5.0, 1.05, -20, 2, 3});
      auto features = ExtractOrbFeatures(testing::View(place.view), OrbOptions{});
      if (!features.ok() || features->descriptors.size() < 1000) continue;
      place.features = std::move(features).value();
      places.push_back(std::move(place));
    }
  }
  return places;
}

OrbFeatures Perturbed(const OrbFeatures& base, std::mt19937_64* rng) {
  OrbFeatures out = base;
  std::uniform_int_distribution<int> flips(0, 10), bit(0, 255);
  std::normal_distribution<float> jitter_px(0.0f, 1.0f);
  for (std::size_t i = 0; i < out.descriptors.size(); ++i) {
    for (int f = flips(*rng); f > 0; --f) {
      const int b = bit(*rng);
      out.descriptors[i][b / 64] ^= std::uint64_t{1} << (b % 64);
    }
    out.keypoints[i].x_px += jitter_px(*rng);
    out.keypoints[i].y_px += jitter_px(*rng);
  }
  return out;
}

}  // namespace
}  // namespace vireloc

int main() {
  using namespace vireloc;
  using bench::MedianMs;
  using bench::PrintJson;
  const std::string vocabulary_path = VIRELOC_DEFAULT_VOCABULARY_PATH;

  std::shared_ptr<const Vocabulary> vocabulary;
  const double load_ms = MedianMs(21, [&] {
    auto loaded = Vocabulary::Load(vocabulary_path);
    if (!loaded.ok()) {
      std::fprintf(stderr, "%s\n", loaded.message().c_str());
      std::exit(1);
    }
    vocabulary = std::make_shared<const Vocabulary>(std::move(loaded).value());
  });
  const double load_cpu_ms = MedianCpuMs(21, [&] { auto again = Vocabulary::Load(vocabulary_path); });
  PrintJson("vocab_load_ms", load_ms,
            Cpu(load_cpu_ms) + ", \"words\": " + std::to_string(vocabulary->word_count()) + ", \"file_bytes\": " +
                std::to_string(vocabulary->ToBytes().size()) + ", \"target\": 5");

  std::fprintf(stderr, "points_bench: extracting real features...\n");
  const std::vector<Place> places = RealPlaces();
  std::fprintf(stderr, "points_bench: %zu real 1000-feature frames\n", places.size());

  BowVector bow;
  FeatureGroups groups;
  std::size_t next = 0;
  const double transform_ms = MedianMs(501, [&] {
    vocabulary->Transform(places[next++ % places.size()].features.descriptors, &bow, &groups, 3);
  });
  const double transform_cpu_ms = MedianCpuMs(501, [&] {
    vocabulary->Transform(places[next++ % places.size()].features.descriptors, &bow, &groups, 3);
  });
  PrintJson("bow_transform_us", transform_ms * 1000.0,
            Cpu(transform_cpu_ms, 1000.0) + ", \"features\": 1000, \"direct_index\": true, \"target\": 300");

  // A 10,000-keyframe map: real features with seeded noise. Beside it, BoW-only
  // databases of 1,000 and 10,000 keyframes time the inverted-index query alone.
  std::mt19937_64 rng(20261214);
  const double rss_before_mb = ResidentMb();
  auto created = VisualMap::Create(vocabulary);
  auto map = std::make_shared<VisualMap>(std::move(created).value());
  internal::KeyframeDatabase database_1000(vocabulary->word_count());
  internal::KeyframeDatabase database_10000(vocabulary->word_count());
  for (int k = 0; k < 10000; ++k) {
    const Place& place = places[k % places.size()];
    const OrbFeatures features = Perturbed(place.features, &rng);
    auto id = map->AddKeyframe(k * 0.1, 0, PlanarPose(k * 0.01, 0, 0), Pose::Identity(), features);
    if (!id.ok()) {
      std::fprintf(stderr, "%s\n", id.message().c_str());
      return 1;
    }
    if ((k + 1) % 2000 == 0) std::fprintf(stderr, "points_bench: %d keyframes\n", k + 1);
  }
  const double rss_after_mb = ResidentMb();
  PrintJson("map_memory_mb_10000", map->MemoryBytes() / 1048576.0,
            "\"rss_delta_mb\": " + std::to_string(rss_after_mb - rss_before_mb) +
                ", \"keyframes\": 10000, \"features_per_keyframe\": 1000, \"target\": 600");
  {
    // The same map as a robot loads it from its file (exact-size posting lists).
    const double before_load_mb = ResidentMb();
    auto loaded = VisualMap::FromBytes(map->ToBytes(), vocabulary);
    PrintJson("map_memory_mb_10000_loaded", loaded->MemoryBytes() / 1048576.0,
              "\"rss_delta_mb\": " + std::to_string(ResidentMb() - before_load_mb) +
                  ", \"target\": 600");
  }
  for (std::uint32_t k = 0; k < 10000; ++k) {
    auto bow = map->keyframe_features(k);
    BowVector v;
    vocabulary->Transform(bow->descriptors, &v);
    if (k < 1000) database_1000.Add(internal::StoredKeyframe{}, v);
    database_10000.Add(internal::StoredKeyframe{}, v);
  }

  PointRelocalizerOptions options;
  options.top_k = 5;
  auto relocalizer = PointRelocalizer::Create(map, options).value();

  std::vector<BowVector> query_bows;
  for (const Place& place : places) {
    auto features = ExtractOrbFeatures(testing::View(place.query), OrbOptions{}).value();
    query_bows.emplace_back();
    vocabulary->Transform(features.descriptors, &query_bows.back());
  }
  const internal::QueryOptions query_options{options.min_shared_word_ratio, options.min_bow_score,
                                             options.max_candidates};
  for (auto* database : {&database_1000, &database_10000}) {
    std::size_t q = 0;
    auto run = [&] { database->Query(query_bows[q++ % query_bows.size()], query_options, nullptr); };
    const double wall_ms = MedianMs(201, run);
    const double cpu_ms = MedianCpuMs(201, run);
    const bool big = database == &database_10000;
    PrintJson(big ? "bow_query_ms_10000" : "bow_query_ms_1000", wall_ms,
              Cpu(cpu_ms) + ", \"keyframes\": " + std::to_string(database->size()) +
                  (big ? ", \"target\": 5" : ""));
  }

  // Whole relocalization from the image, top-5 matched, and how often the top guess
  // comes from the query's own place.
  next = 0;
  int correct = 0, total = 0;
  double extract = 0, transform = 0, query = 0, match = 0;
  const double relocalize_cpu_ms = MedianCpuMs(static_cast<int>(places.size()), [&] {
    relocalizer.Relocalize(testing::View(places[next++ % places.size()].query));
  });
  next = 0;
  const double relocalize_ms = MedianMs(static_cast<int>(places.size()) * 2, [&] {
    const std::size_t i = next++ % places.size();
    auto result = relocalizer.Relocalize(testing::View(places[i].query));
    ++total;
    if (result->status == PointRelocalizationStatus::kFound &&
        result->guesses[0].keyframe_id % places.size() == i) {
      ++correct;
    }
    extract += result->extract_ms;
    transform += result->bow_ms;
    query += result->query_ms;
    match += result->match_ms;
  });
  char stages[256];
  std::snprintf(stages, sizeof stages,
                "\"cpu\": %.3f, \"keyframes\": 10000, \"top_k\": 5, \"mean_extract_ms\": %.3f, "
                "\"mean_bow_ms\": %.3f, \"mean_query_ms\": %.3f, \"mean_match_ms\": %.3f, "
                "\"top1_same_place\": %.3f, \"target\": 30",
                relocalize_cpu_ms, extract / total, transform / total, query / total, match / total,
                double(correct) / total);
  PrintJson("relocalize_ms", relocalize_ms, stages);

  // Brute force: the same matcher against every keyframe (no inverted index).
  std::fprintf(stderr, "points_bench: brute force over 10,000 keyframes...\n");
  next = 0;
  int brute_correct = 0, brute_total = 0;
  const double brute_ms = MedianCpuMs(5, [&] {
    const std::size_t i = (next++ * 7) % places.size();
    auto features = ExtractOrbFeatures(testing::View(places[i].query), OrbOptions{});
    auto result = relocalizer.RelocalizeBruteForce(*features);
    ++brute_total;
    if (result->status == PointRelocalizationStatus::kFound &&
        result->guesses[0].keyframe_id % places.size() == i) {
      ++brute_correct;
    }
  });
  PrintJson("bruteforce_relocalize_ms", brute_ms,
            "\"clock\": \"cpu\", \"keyframes\": 10000, \"speedup_cpu\": " +
                std::to_string(brute_ms / relocalize_cpu_ms) +
                ", \"top1_same_place\": " + std::to_string(double(brute_correct) / brute_total) +
                ", \"target_speedup\": 20");
  return 0;
}
