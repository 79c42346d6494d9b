// Metrics of a relocalization run computed from per-attempt records: percentiles of
// the error distributions, the shares within the paper's (distance, angle) bands, and
// regression thresholds. Pure functions on plain data, so they are unit-testable
// without the simulator. This is the only place that compares guesses with ground truth.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/evaluation/credibility_calibration.hpp"
#include "sim/scenario/spec/scenario_spec.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/pose_guess.hpp"

namespace vireloc::sim {

constexpr double kMissing = std::numeric_limits<double>::infinity();

// Position and heading error of an estimate against ground truth. A missing estimate
// has infinite errors, so it counts as a failure in every share and percentile.
struct PoseError {
  double position_m = kMissing;
  double angle_deg = kMissing;
  bool within(double max_m, double max_deg) const {
    return position_m <= max_m && angle_deg <= max_deg;
  }
};

PoseError ComparePoses(const Pose& X_WB_true, const Pose& X_WB_estimate);

// The success rule of ARCHITECTURE.md: final pose within 0.10 m and 2 degrees.
constexpr double kSuccessMaxM = 0.10;
constexpr double kSuccessMaxDeg = 2.0;

// A wrong accept: the localizer accepted a pose, and it is off by more than this. A
// robot that believes such a pose is worse off than one that knows it is lost.
constexpr double kWrongAcceptMaxM = 0.5;
constexpr double kWrongAcceptMaxDeg = 5.0;
inline bool IsWrongAccept(bool accepted, const PoseError& error) {
  return accepted && !error.within(kWrongAcceptMaxM, kWrongAcceptMaxDeg);
}

// Timing of one attempt's stages, milliseconds.
struct AttemptTiming {
  double capture_ms = 0;
  double points_ms = 0;
  double objects_ms = 0;
  double localizer_ms = 0;
};

// One guess of the ranked list and how far it was from the truth: whether it lay within
// the localizer's window is what its credibility predicts.
struct GuessOutcome {
  PoseGuess guess;
  PoseError error;
  bool within_window = false;
};

// One relocalization attempt as the evaluation sees it.
struct AttemptRecord {
  int index = 0;
  double time_s = 0;  // TUM timestamp
  // The true pose in the SLAM's map frame (slam_map_frame.hpp), which every error
  // below is measured against: the map is the SLAM's, with its drift.
  Pose X_MB_true = Pose::Identity();
  int guesses = 0;                     // guesses the add-on returned (<= top_k)
  std::vector<GuessOutcome> ranked;    // those guesses, best first, judged
  std::optional<Pose> X_WB_top_guess;  // the add-on's first guess, if any
  PoseError top_guess;                 // error of the add-on's first guess
  PoseError best_of_top_k;             // smallest position error among the top-K guesses
  PoseError top_point_guess;           // per pipeline (both mode records both; others one)
  PoseError top_object_guess;
  // What the guesses rest on (the paper's Fig. 4 and 11): the top point guess's ORB
  // matches, the top object guess's mean IoU (1 - its score) and inliers, the
  // detections the object pipeline could use, and how many map objects the cameras
  // truly saw (-1: not evaluated, e.g. points only). Missing guess: -1 / kMissing.
  int top_point_guess_matches = -1;
  int top_point_guess_inliers = -1;  // PnP inliers when the top point guess is metric
  double top_object_guess_mean_iou = kMissing;
  int top_object_guess_inliers = -1;
  int usable_detections = 0;
  int map_objects_in_view = -1;
  int accepted_rank = -1;          // 0-based rank of the guess the localizer accepted, -1 none
  std::optional<Pose> X_WB_final;  // the localizer's pose, absent when "not found"
  PoseError final_error;
  bool success = false;
  bool wrong_accept = false;  // accepted, but off by more than 0.5 m or 5 deg
  // The "without add-on" baseline (kidnap scenarios): localizer seeded from the last
  // known pose / map origin.
  std::optional<PoseError> baseline_error;
  bool baseline_success = false;
  bool baseline_wrong_accept = false;
  // The LiDAR-only global search (2D kidnap scenarios): the whole map, every heading.
  std::optional<PoseError> baseline_global_error;
  bool baseline_global_success = false;
  bool baseline_global_wrong_accept = false;
  double baseline_global_ms = 0;
  // The visual check of the LiDAR stage's accepts (VisualCheckOptions). Without it the
  // first accepted pose would have been final: `unchecked_*` judge that pose.
  PoseError unchecked_error;
  bool unchecked_success = false;
  bool unchecked_wrong_accept = false;
  int refusals = 0;                 // accepts the check refused
  int refusals_of_right_poses = 0;  // ... of which within 0.5 m and 5 deg (a lost success)
  std::string check_verdict;        // of the final pose: "consistent", "unknown"; "" unchecked
  std::string check_cameras;        // per camera "matched/predicted", space-separated
  // The global search's answer after the check (refused: not found), when it was checked.
  std::optional<bool> baseline_global_refused;
  bool baseline_global_checked_success = false;
  bool baseline_global_checked_wrong_accept = false;
  // Multi-view attempts: the same attempt with the last view alone.
  std::optional<bool> single_view_success;
  bool single_view_wrong_accept = false;
  AttemptTiming timing;
};

// Nearest-rank percentile (p in [0, 1]) of `values`; kMissing entries sort last.
// Returns kMissing for an empty list.
double Percentile(std::vector<double> values, double p);

struct Distribution {
  double p50 = kMissing, p90 = kMissing, max = kMissing;
};
Distribution Summarize(const std::vector<double>& values);

struct Shares {
  double within_0_25m_2deg = 0, within_0_5m_5deg = 0, within_5m_10deg = 0, within_5m = 0;
  double within_1m = 0;  // position only: issue 3's top-1 keyframe acceptance
};
Shares ComputeShares(const std::vector<PoseError>& errors);

// How well the mapping session reconstructed the scene's objects (see
// object_reconstruction_eval.hpp); present when the run mapped objects.
struct ReconstructionMetrics {
  int eligible = 0;  // true objects detected in enough mapping frames
  int within = 0;    // ... reconstructed close enough to the true centre
  int map_objects = 0;
  int ghosts = 0;  // map objects near no true object of their label
  double within_share = 0;
  double center_error_m_p50 = kMissing;  // over eligible objects (unmatched: missing)
  struct Entry {
    std::string name, label;  // the scene's object
    int detected_frames = 0;
    double view_span_deg = 0;  // how far apart its viewing directions were
    int map_object_id = -1;    // -1: no map object matched
    double center_error_m = kMissing;
    bool within = false;  // matched within the cut
    // Map minus true centre in W, and the true axis-aligned size: where the error
    // points (along the view, into a wall) says more than its length.
    Eigen::Vector3d center_error_W_m = Eigen::Vector3d::Constant(kMissing);
    Eigen::Vector3d true_size_W_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d true_center_W_m = Eigen::Vector3d::Zero();  // in the SLAM's map frame
  };
  std::vector<Entry> entries;  // one per eligible object, by instance id
};

// The 95 % Wilson score interval of a rate (successes of trials): at the 12-48 attempts
// of a scenario a rate is known to about +-10-20 points, and a threshold can be put on
// the interval's bound instead of the point estimate.
struct RateInterval {
  double low = 0.0, high = 1.0;
  int successes = 0, trials = 0;
};
RateInterval WilsonInterval(int successes, int trials, double z = 1.96);

// Everything summary.json holds except timing and identification.
struct RunMetrics {
  int attempts = 0;
  double success_rate = 0;
  double wrong_accept_rate = 0;  // share of attempts that ended in a wrong accept
  Distribution guess_error_m, guess_error_deg, best_of_top_k_error_m, final_error_m;
  Shares guess_shares;
  std::optional<Distribution> points_guess_error_m, objects_guess_error_m;
  std::optional<Shares> points_guess_shares, objects_guess_shares;
  std::optional<double> baseline_success_rate;
  std::optional<double> baseline_wrong_accept_rate;
  // Per attempt, the add-on's own time (both pipelines and the localizer's check of its
  // guesses), to weigh against the global search's.
  double attempt_time_ms_p50 = kMissing;
  struct GlobalBaseline {
    double success_rate = 0, wrong_accept_rate = 0;
    double time_ms_p50 = kMissing;
    Distribution final_error_m;
  };
  std::optional<GlobalBaseline> baseline_global;
  // The visual check's effect: the add-on without it (its first accept final), what it
  // refused, and the global search with the check (present when its answers were checked).
  struct VisualCheck {
    double unchecked_success_rate = 0, unchecked_wrong_accept_rate = 0;
    int refusals = 0, refusals_of_right_poses = 0;
    int unverified_accepts = 0;  // final poses the check could not judge ("unknown")
    std::optional<double> global_checked_success_rate, global_checked_wrong_accept_rate;
  };
  VisualCheck visual_check;
  // Multi-view runs: the attempts with their last view alone (present when multi-view).
  struct SingleView {
    double success_rate = 0, wrong_accept_rate = 0;
  };
  std::optional<SingleView> single_view;
  // The guesses' credibility against their outcomes: every ranked guess, and the top
  // guesses alone (what a robot handing one pose over relies on). Absent without guesses.
  struct Credibility {
    CredibilityCalibration all, top;
  };
  std::optional<Credibility> credibility;
  std::optional<Distribution> baseline_final_error_m;
  double mean_accepted_rank = kMissing;                        // over accepted attempts
  std::optional<ReconstructionMetrics> object_reconstruction;  // set by the runner
  // Per rate metric ("success_rate", "baseline_global.wrong_accept_rate", ...): its
  // interval; thresholds name its bounds "<rate>.lower95" and "<rate>.upper95".
  std::map<std::string, RateInterval> rate_intervals;
};

RunMetrics ComputeMetrics(const std::vector<AttemptRecord>& attempts, FeatureMode mode);

// Threshold metric names (dotted, as they appear in summary.json).
const std::vector<std::string>& ThresholdMetricNames();
bool IsThresholdMetric(const std::string& name);
bool IsComparator(const std::string& comparator);

// The value of a named metric; NaN when the run has no such value (for instance
// baseline.success_rate outside kidnap scenarios). Error percentiles are infinite when
// that share of attempts had no estimate at all.
double MetricValue(const RunMetrics& metrics, const std::string& name);

struct ThresholdResult {
  ThresholdSpec spec;
  double value = kMissing;
  bool pass = false;
};

// A NaN value (metric absent) never passes; infinity compares as a number.
bool Compare(double value, const std::string& comparator, double limit);
std::vector<ThresholdResult> EvaluateThresholds(const RunMetrics& metrics,
                                                const std::vector<ThresholdSpec>& thresholds);

}  // namespace vireloc::sim
