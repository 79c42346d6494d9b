// Point-feature benchmarks (issues 3 and 17): vocabulary load, BoW transform, the
// inverted-index query at 1,000 and 10,000 keyframes, the memory of a 10,000-keyframe
// map, and whole relocalization against brute force over every keyframe (same run),
// for speed and for how often each names the right place.
//
// The 10,000 keyframes are 10,000 distinct images: seeded 640x480 crops of the real
// photographs in /usr/share/wallpapers at varying position, scale (0.7-1.5) and
// rotation (+-10 deg), no two overlapping by more than IoU 0.6 (so every query has one
// clearly best keyframe), each with at least the map's policy.min_features ORB
// features (photo_crops.hpp). `distinct_keyframes` counts distinct crop images (by
// pixel hash) and distinct descriptor sets: both must be 10,000.
//
// Queries are new crops of the same places (a keyframe's crop shifted by up to 10 %,
// scaled by 0.9-1.1, turned by up to 5 deg, re-lit by +-25 levels, noise sigma 2);
// the ground truth is the keyframe whose crop overlaps the query most (IoU). The
// relocalizer (BoW candidates, then ORB matching, as the product runs it) and brute
// force (the same matcher against all 10,000 keyframes, RelocalizeBruteForce) answer
// the same queries; `top1_vs_bruteforce` is the ratio of their top-1 rates (target
// >= 0.95). Progress on stderr, one JSON object per line on stdout.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "map/keyframe_database.hpp"
#include "photo_crops.hpp"
#include "vireloc/point_relocalizer.hpp"
#include "vireloc/visual_map.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc {
namespace {

using bench::Crop;
using bench::Photo;
using bench::PrintJson;

constexpr int kKeyframes = 10000;
constexpr int kQueries = 300;
constexpr double kMaxKeyframeIou = 0.6;
constexpr int kProbeCropsPerPhoto = 16;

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
  return bench::Median(std::move(samples));
}

std::string Cpu(double ms, double scale = 1.0) { return "\"cpu\": " + std::to_string(ms * scale); }
std::string Member(const std::string& name, double value) {
  return ", \"" + name + "\": " + std::to_string(value);
}

double ResidentMb() {
  long pages = 0, resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  std::fclose(f);
  return resident * 4096.0 / (1024.0 * 1024.0);
}

// A 64-bit hash of a byte range, 8 bytes at a time (only to tell images apart).
std::uint64_t HashBytes(const std::uint8_t* data, std::size_t size, std::uint64_t h = 1469598103) {
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, data + i, 8);
    h = (h ^ word) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
  }
  for (; i < size; ++i) h = (h ^ data[i]) * 0x100000001B3ull;
  return h;
}

std::uint64_t HashImage(const cv::Mat& gray) {
  std::uint64_t h = 1469598103;
  for (int row = 0; row < gray.rows; ++row) h = HashBytes(gray.ptr(row), gray.cols, h);
  return h;
}

// The descriptor set as a set: the same descriptors in another order hash the same.
std::uint64_t HashDescriptorSet(std::vector<OrbDescriptor> descriptors) {
  std::sort(descriptors.begin(), descriptors.end());
  return HashBytes(reinterpret_cast<const std::uint8_t*>(descriptors.data()),
                   descriptors.size() * sizeof(OrbDescriptor));
}

void Fail(const std::string& message) {
  std::fprintf(stderr, "points_bench: %s\n", message.c_str());
  std::exit(1);
}

OrbFeatures Extract(const cv::Mat& gray) {
  auto features = ExtractOrbFeatures(testing::View(gray), OrbOptions{});
  if (!features.ok()) Fail(features.message());
  return std::move(features).value();
}

// How many keyframes each photo gets: its area times the share of probe crops with
// enough features. Why: many wallpapers are smooth gradients whose crops have almost
// no corners; drawing crops there would mostly be thrown away after ORB.
std::vector<double> PhotoWeights(const std::vector<Photo>& photos, int min_features,
                                 std::mt19937_64* rng) {
  std::vector<double> weights;
  for (int p = 0; p < static_cast<int>(photos.size()); ++p) {
    int usable = 0;
    for (int i = 0; i < kProbeCropsPerPhoto; ++i) {
      const Crop crop = bench::RandomCrop(photos, p, rng);
      usable += Extract(bench::RenderCrop(photos[p], crop)).descriptors.size() >=
                static_cast<std::size_t>(min_features);
    }
    weights.push_back(static_cast<double>(photos[p].gray.total()) * usable / kProbeCropsPerPhoto);
    std::fprintf(stderr, "points_bench: %-13s %5dx%-5d %2d/%d probe crops usable\n",
                 photos[p].name.c_str(), photos[p].gray.cols, photos[p].gray.rows, usable,
                 kProbeCropsPerPhoto);
  }
  return weights;
}

struct KeyframeSet {
  std::vector<Crop> crops;                           // index = map keyframe id
  std::vector<std::vector<std::uint32_t>> of_photo;  // keyframe ids per photo
  std::size_t distinct_images = 0;
  std::size_t distinct_descriptor_sets = 0;
  std::size_t too_few_features = 0;  // crops drawn, then dropped after ORB
  std::size_t too_close = 0;         // crops drawn, then dropped for overlapping a keyframe
  double features = 0;               // total over the kept keyframes
};

bool OverlapsKeyframe(const KeyframeSet& set, const Crop& crop) {
  for (std::uint32_t id : set.of_photo[crop.photo]) {
    if (bench::CropIou(crop, set.crops[id]) > kMaxKeyframeIou) return true;
  }
  return false;
}

// Draws crops until `count` of them are keyframes of `map`.
KeyframeSet AddDistinctKeyframes(const std::vector<Photo>& photos, int count, VisualMap* map,
                                 std::mt19937_64* rng) {
  const int min_features = map->options().policy.min_features;
  const std::vector<double> weights = PhotoWeights(photos, min_features, rng);
  std::discrete_distribution<int> pick_photo(weights.begin(), weights.end());
  KeyframeSet set;
  set.of_photo.resize(photos.size());
  std::set<std::uint64_t> images, descriptor_sets;
  while (static_cast<int>(set.crops.size()) < count) {
    const Crop crop = bench::RandomCrop(photos, pick_photo(*rng), rng);
    if (OverlapsKeyframe(set, crop)) {
      ++set.too_close;
      continue;
    }
    const cv::Mat image = bench::RenderCrop(photos[crop.photo], crop);
    const OrbFeatures features = Extract(image);
    if (features.descriptors.size() < static_cast<std::size_t>(min_features)) {
      ++set.too_few_features;
      continue;
    }
    const std::size_t k = set.crops.size();
    auto id = map->AddKeyframe(k * 0.1, 0, PlanarPose(k * 0.01, 0, 0), Pose::Identity(), features);
    if (!id.ok()) Fail(id.message());
    images.insert(HashImage(image));
    descriptor_sets.insert(HashDescriptorSet(features.descriptors));
    set.features += features.descriptors.size();
    set.of_photo[crop.photo].push_back(*id);
    set.crops.push_back(crop);
    if ((k + 1) % 2000 == 0) std::fprintf(stderr, "points_bench: %zu keyframes\n", k + 1);
  }
  set.distinct_images = images.size();
  set.distinct_descriptor_sets = descriptor_sets.size();
  return set;
}

struct Query {
  cv::Mat image;
  OrbFeatures features;     // what the relocalizer extracts from `image`
  std::uint32_t truth = 0;  // the keyframe whose crop overlaps the query's most
  double truth_iou = 0, second_iou = 0;
  Crop crop;
};

Query MakeQuery(const std::vector<Photo>& photos, const KeyframeSet& set, std::mt19937_64* rng) {
  std::uniform_int_distribution<std::size_t> keyframe(0, set.crops.size() - 1);
  std::uniform_real_distribution<double> brightness(-25.0, 25.0);
  Query query;
  query.crop = bench::RevisitCrop(photos, set.crops[keyframe(*rng)], rng);
  const bench::Relight relight{brightness(*rng), 2.0, static_cast<unsigned>((*rng)())};
  query.image = bench::RenderCrop(photos[query.crop.photo], query.crop, relight);
  query.features = Extract(query.image);
  for (std::uint32_t id : set.of_photo[query.crop.photo]) {
    const double iou = bench::CropIou(query.crop, set.crops[id]);
    if (iou > query.truth_iou) {
      query.second_iou = query.truth_iou;
      query.truth_iou = iou;
      query.truth = id;
    } else {
      query.second_iou = std::max(query.second_iou, iou);
    }
  }
  return query;
}

// How often an answer names the query's place: the best keyframe first (top-1), among
// the guesses (top-5), or a keyframe that sees at least a third of it first; and
// top-1 over the queries with >= kRichFeatures features alone, since the few-feature
// views are where the two methods part.
constexpr std::size_t kRichFeatures = 500;

struct PlaceScore {
  int queries = 0, top1 = 0, top5 = 0, top1_overlapping = 0, rich_queries = 0, rich_top1 = 0;
  std::vector<bool> top1_hit;  // per query, in order

  void Add(const PointRelocalization& result, const Query& query, const KeyframeSet& set) {
    ++queries;
    const bool rich = query.features.descriptors.size() >= kRichFeatures;
    rich_queries += rich;
    const bool found = result.status == PointRelocalizationStatus::kFound;
    const bool hit = found && result.guesses[0].keyframe_id == query.truth;
    top1_hit.push_back(hit);
    if (!found) return;
    top1 += hit;
    rich_top1 += rich && hit;
    for (const PointGuess& guess : result.guesses) top5 += guess.keyframe_id == query.truth;
    const Crop& first = set.crops[result.guesses[0].keyframe_id];
    top1_overlapping += bench::CropIou(query.crop, first) >= 1 / 3.0;
  }
  double Top1() const { return double(top1) / queries; }
  double RichTop1() const { return rich_queries > 0 ? double(rich_top1) / rich_queries : 0.0; }
  double PoorTop1() const {
    const int poor = queries - rich_queries;
    return poor > 0 ? double(top1 - rich_top1) / poor : 0.0;
  }
  std::string Json() const {
    return Member("top1_same_place", Top1()) + Member("top5_same_place", double(top5) / queries) +
           Member("top1_overlapping", double(top1_overlapping) / queries) +
           Member("top1_queries_500_features", RichTop1()) +
           Member("top1_queries_under_500_features", PoorTop1()) +
           ", \"queries\": " + std::to_string(queries) +
           ", \"queries_500_features\": " + std::to_string(rich_queries);
  }
};

std::shared_ptr<const Vocabulary> LoadVocabulary(const std::string& path) {
  std::shared_ptr<const Vocabulary> vocabulary;
  const double load_ms = bench::MedianMs(21, [&] {
    auto loaded = Vocabulary::Load(path);
    if (!loaded.ok()) Fail(loaded.message());
    vocabulary = std::make_shared<const Vocabulary>(std::move(loaded).value());
  });
  const double load_cpu_ms = MedianCpuMs(21, [&] { auto again = Vocabulary::Load(path); });
  PrintJson("vocab_load_ms", load_ms,
            Cpu(load_cpu_ms) + ", \"words\": " + std::to_string(vocabulary->word_count()) +
                ", \"file_bytes\": " + std::to_string(vocabulary->ToBytes().size()) +
                ", \"target\": 5");
  return vocabulary;
}

void PrintDistinct(const KeyframeSet& set, const std::vector<Photo>& photos) {
  int photos_used = 0;
  for (const auto& ids : set.of_photo) photos_used += !ids.empty();
  PrintJson("distinct_keyframes", static_cast<double>(set.distinct_images),
            "\"keyframes\": " + std::to_string(set.crops.size()) +
                ", \"distinct_descriptor_sets\": " + std::to_string(set.distinct_descriptor_sets) +
                ", \"photos\": " + std::to_string(photos_used) + ", \"photos_found\": " +
                std::to_string(photos.size()) + Member("max_keyframe_iou", kMaxKeyframeIou) +
                Member("mean_features", set.features / set.crops.size()) +
                ", \"dropped_too_few_features\": " + std::to_string(set.too_few_features) +
                ", \"dropped_too_close\": " + std::to_string(set.too_close) +
                ", \"target\": " + std::to_string(kKeyframes));
}

void PrintMemory(const VisualMap& map, const std::shared_ptr<const Vocabulary>& vocabulary,
                 double rss_delta_mb, double mean_features) {
  PrintJson("map_memory_mb_10000", map.MemoryBytes() / 1048576.0,
            "\"rss_delta_mb\": " + std::to_string(rss_delta_mb) +
                ", \"keyframes\": " + std::to_string(map.keyframe_count()) +
                Member("mean_features_per_keyframe", mean_features) +
                // Why a projection: the target is for 1000-feature keyframes, and the
                // features (48 bytes each) are most of the map.
                Member("projected_mb_1000_features",
                       map.MemoryBytes() / 1048576.0 * 1000.0 / mean_features) +
                ", \"target\": 600");
  // The same map as a robot loads it from its file (exact-size posting lists).
  const double before_load_mb = ResidentMb();
  auto loaded = VisualMap::FromBytes(map.ToBytes(), vocabulary);
  if (!loaded.ok()) Fail(loaded.message());
  PrintJson(
      "map_memory_mb_10000_loaded", loaded->MemoryBytes() / 1048576.0,
      "\"rss_delta_mb\": " + std::to_string(ResidentMb() - before_load_mb) + ", \"target\": 600");
}

void BenchTransform(const VisualMap& map) {
  std::vector<OrbFeatures> sample;
  for (std::uint32_t k = 0; k < 64; ++k) sample.push_back(*map.keyframe_features(k * 151));
  BowVector bow;
  FeatureGroups groups;
  std::size_t next = 0, features = 0;
  const auto transform = [&] {
    const OrbFeatures& f = sample[next++ % sample.size()];
    features += f.descriptors.size();
    map.vocabulary().Transform(f.descriptors, &bow, &groups, 3);
  };
  const double wall_ms = bench::MedianMs(501, transform);
  const double cpu_ms = MedianCpuMs(501, transform);
  PrintJson("bow_transform_us", wall_ms * 1000.0,
            Cpu(cpu_ms, 1000.0) + Member("mean_features", double(features) / 1002) +
                ", \"direct_index\": true, \"target\": 300");
}

// BoW-only databases of the first 1,000 keyframes (a random subset: keyframes were
// drawn in random order) and of all 10,000, and the queries' BoW vectors.
struct BowIndex {
  internal::KeyframeDatabase database_1000, database_10000;
  std::vector<BowVector> query_bows;

  BowIndex(const VisualMap& map, const std::vector<Query>& queries)
      : database_1000(map.vocabulary().word_count()),
        database_10000(map.vocabulary().word_count()),
        query_bows(queries.size()) {
    for (std::uint32_t k = 0; k < map.keyframe_count(); ++k) {
      const BowVector bow = *map.keyframe_bow(k);
      if (k < 1000) database_1000.Add(internal::StoredKeyframe{}, bow);
      database_10000.Add(internal::StoredKeyframe{}, bow);
    }
    for (std::size_t q = 0; q < queries.size(); ++q) {
      map.vocabulary().Transform(queries[q].features.descriptors, &query_bows[q]);
    }
  }
};

internal::QueryOptions BowQueryOptions(const PointRelocalizerOptions& options) {
  return {options.min_shared_word_ratio, options.min_bow_score, options.max_candidates};
}

// The inverted-index query alone.
void BenchBowQuery(const BowIndex& index, const PointRelocalizerOptions& options) {
  const internal::QueryOptions query_options = BowQueryOptions(options);
  for (const auto* database : {&index.database_1000, &index.database_10000}) {
    std::size_t q = 0;
    auto run = [&] {
      database->Query(index.query_bows[q++ % index.query_bows.size()], query_options, nullptr);
    };
    const double wall_ms = bench::MedianMs(201, run);
    const double cpu_ms = MedianCpuMs(201, run);
    const bool big = database == &index.database_10000;
    PrintJson(big ? "bow_query_ms_10000" : "bow_query_ms_1000", wall_ms,
              Cpu(cpu_ms) + ", \"keyframes\": " + std::to_string(database->size()) +
                  (big ? ", \"target\": 5" : ""));
  }
}

// Whole relocalization from the image, top-5 matched: timing and place score.
PlaceScore BenchRelocalize(const PointRelocalizer& relocalizer, const std::vector<Query>& queries,
                           const KeyframeSet& set, double* cpu_ms_out) {
  std::size_t next = 0;
  const double cpu_ms = MedianCpuMs(static_cast<int>(queries.size()), [&] {
    relocalizer.Relocalize(testing::View(queries[next++ % queries.size()].image));
  });
  next = 0;
  PlaceScore score;
  double extract = 0, transform = 0, query = 0, match = 0;
  const double wall_ms = bench::MedianMs(static_cast<int>(queries.size()), [&] {
    const Query& q = queries[next++ % queries.size()];
    auto result = relocalizer.Relocalize(testing::View(q.image));
    if (!result.ok()) Fail(result.message());
    score.Add(*result, q, set);
    extract += result->extract_ms;
    transform += result->bow_ms;
    query += result->query_ms;
    match += result->match_ms;
  });
  const double n = score.queries;
  PrintJson("relocalize_ms", wall_ms,
            Cpu(cpu_ms) + ", \"keyframes\": " + std::to_string(set.crops.size()) +
                ", \"top_k\": 5" + Member("mean_extract_ms", extract / n) +
                Member("mean_bow_ms", transform / n) + Member("mean_query_ms", query / n) +
                Member("mean_match_ms", match / n) + score.Json() + ", \"target\": 30");
  *cpu_ms_out = cpu_ms;
  return score;
}

// Brute force: the same matcher against every keyframe (no inverted index), on every
// query, from the same features the relocalizer extracts (ORB is deterministic).
PlaceScore BenchBruteForce(const PointRelocalizer& relocalizer, const std::vector<Query>& queries,
                           const KeyframeSet& set, double relocalize_cpu_ms) {
  std::fprintf(stderr, "points_bench: brute force, %zu queries x %zu keyframes...\n",
               queries.size(), set.crops.size());
  std::size_t next = 0;
  PlaceScore score;
  const double cpu_ms = MedianCpuMs(static_cast<int>(queries.size()), [&] {
    const Query& q = queries[next++];
    auto result = relocalizer.RelocalizeBruteForce(q.features);
    if (!result.ok()) Fail(result.message());
    score.Add(*result, q, set);
  });
  PrintJson("bruteforce_relocalize_ms", cpu_ms,
            "\"clock\": \"cpu\", \"keyframes\": " + std::to_string(set.crops.size()) +
                ", \"keyframes_searched\": \"all\"" +
                Member("speedup_cpu", cpu_ms / relocalize_cpu_ms) + score.Json() +
                ", \"target_speedup\": 20");
  return score;
}

// Why the relocalizer missed a place brute force found: the true keyframe failed the
// shared-word filter (fewer than min_shared_word_ratio x the best sharer's words), or
// passed it but scored below the max_candidates best, or was a candidate and matching
// ranked another first (ties only: it is the same matcher).
void PrintBowMisses(const BowIndex& index, const std::vector<Query>& queries, const PlaceScore& bow,
                    const PlaceScore& brute, const PointRelocalizerOptions& options) {
  int misses = 0, shared_words = 0, score_rank = 0, matching = 0, gains = 0;
  const internal::QueryOptions product = BowQueryOptions(options);
  const internal::QueryOptions no_rank_cut{options.min_shared_word_ratio, options.min_bow_score,
                                           static_cast<int>(index.database_10000.size())};
  const auto contains = [](const std::vector<internal::QueryCandidate>& candidates,
                           std::uint32_t keyframe) {
    return std::any_of(candidates.begin(), candidates.end(),
                       [&](const internal::QueryCandidate& c) { return c.keyframe == keyframe; });
  };
  for (std::size_t q = 0; q < queries.size(); ++q) {
    gains += bow.top1_hit[q] && !brute.top1_hit[q];
    if (bow.top1_hit[q] || !brute.top1_hit[q]) continue;
    ++misses;
    const BowVector& query_bow = index.query_bows[q];
    if (contains(index.database_10000.Query(query_bow, product, nullptr), queries[q].truth)) {
      ++matching;
    } else if (contains(index.database_10000.Query(query_bow, no_rank_cut, nullptr),
                        queries[q].truth)) {
      ++score_rank;
    } else {
      ++shared_words;
    }
  }
  PrintJson(
      "bow_misses", misses,
      "\"informative\": true, \"truth_failed_shared_words\": " + std::to_string(shared_words) +
          ", \"truth_beyond_max_candidates\": " + std::to_string(score_rank) +
          ", \"truth_candidate_outranked\": " + std::to_string(matching) +
          ", \"bow_right_bruteforce_wrong\": " + std::to_string(gains));
}

void PrintQueryTruth(const std::vector<Query>& queries) {
  std::vector<double> best, second;
  for (const Query& q : queries) {
    best.push_back(q.truth_iou);
    second.push_back(q.second_iou);
  }
  PrintJson("points_query_truth_iou", bench::Median(best),
            "\"informative\": true" + Member("median_second_best_iou", bench::Median(second)));
}

}  // namespace
}  // namespace vireloc

int main() {
  using namespace vireloc;
  const auto vocabulary = LoadVocabulary(VIRELOC_DEFAULT_VOCABULARY_PATH);
  const std::vector<bench::Photo> photos = bench::LoadWallpapers();
  if (photos.empty()) Fail("no photographs in /usr/share/wallpapers");
  std::mt19937_64 rng(20261214);
  const auto start = std::chrono::steady_clock::now();
  const auto progress = [&](const char* stage) {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    std::fprintf(stderr, "points_bench: %.0f s: %s\n", elapsed.count(), stage);
  };

  std::fprintf(stderr, "points_bench: %d distinct keyframes from %zu photos...\n", kKeyframes,
               photos.size());
  const double rss_before_mb = ResidentMb();
  auto map = std::make_shared<VisualMap>(std::move(VisualMap::Create(vocabulary)).value());
  const KeyframeSet set = AddDistinctKeyframes(photos, kKeyframes, map.get(), &rng);
  const double rss_delta_mb = ResidentMb() - rss_before_mb;
  PrintDistinct(set, photos);
  PrintMemory(*map, vocabulary, rss_delta_mb, set.features / set.crops.size());
  BenchTransform(*map);
  progress("map built");

  std::vector<Query> queries;
  for (int q = 0; q < kQueries; ++q) queries.push_back(MakeQuery(photos, set, &rng));
  PrintQueryTruth(queries);
  progress("queries made");
  PointRelocalizerOptions options;
  options.top_k = 5;
  const BowIndex index(*map, queries);
  BenchBowQuery(index, options);
  const PointRelocalizer relocalizer = PointRelocalizer::Create(map, options).value();
  double relocalize_cpu_ms = 0;
  const PlaceScore bow = BenchRelocalize(relocalizer, queries, set, &relocalize_cpu_ms);
  const PlaceScore brute = BenchBruteForce(relocalizer, queries, set, relocalize_cpu_ms);
  progress("brute force done");
  PrintBowMisses(index, queries, bow, brute, options);
  const double ratio = brute.Top1() > 0 ? bow.Top1() / brute.Top1() : 0.0;
  const double rich_ratio = brute.RichTop1() > 0 ? bow.RichTop1() / brute.RichTop1() : 0.0;
  PrintJson("top1_vs_bruteforce", ratio,
            std::string("\"target\": 0.95, \"met\": ") + (ratio >= 0.95 ? "true" : "false") +
                Member("bow_top1", bow.Top1()) + Member("bruteforce_top1", brute.Top1()) +
                Member("ratio_queries_500_features", rich_ratio));
  return 0;
}
