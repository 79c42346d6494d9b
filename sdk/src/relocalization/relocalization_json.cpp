// One JSON layout for a Relocalization, shared by the CLI and robots' logs.
#include <nlohmann/json.hpp>

#include "vireloc/relocalizer.hpp"

namespace vireloc {
namespace {

nlohmann::json GuessJson(const PoseGuess& guess) {
  const Eigen::Vector3d p = guess.X_WB.translation();
  const Eigen::Quaterniond q(guess.X_WB.linear());
  std::vector<double> covariance(guess.covariance.data(), guess.covariance.data() + 36);
  // Eigen stores column-major; the matrix is symmetric, so the order is the same.
  return {{"source", ToString(guess.source)},
          {"camera", guess.camera_id},
          {"pose",
           {{"x", p.x()},
            {"y", p.y()},
            {"z", p.z()},
            {"qx", q.x()},
            {"qy", q.y()},
            {"qz", q.z()},
            {"qw", q.w()}}},
          {"score", guess.score},
          {"matches", guess.matches},
          {"metric", guess.metric},
          {"inliers", guess.inliers},
          {"views", guess.views},
          {"credibility", guess.credibility},
          {"corroborated", guess.agreement.corroborated},
          {"rival_share", guess.agreement.rival_share},
          {"map_share", guess.agreement.map_share},
          {"view_agreement", guess.agreement.view_agreement},
          {"keyframe", guess.keyframe_id},
          {"heading_known", guess.heading_known},
          {"covariance", covariance}};
}

nlohmann::json GuessesJson(const std::vector<PoseGuess>& guesses) {
  nlohmann::json out = nlohmann::json::array();
  for (const PoseGuess& guess : guesses) out.push_back(GuessJson(guess));
  return out;
}

}  // namespace

std::string ToJson(const Relocalization& relocalization) {
  const RelocalizationTimings& t = relocalization.timings;
  const nlohmann::json out = {{"status", ToString(relocalization.status)},
                              {"reason", relocalization.reason},
                              {"notes", relocalization.notes},
                              {"usable_detections", relocalization.usable_detections},
                              {"guesses", GuessesJson(relocalization.guesses)},
                              {"point_guesses", GuessesJson(relocalization.point_guesses)},
                              {"object_guesses", GuessesJson(relocalization.object_guesses)},
                              {"timing_ms",
                               {{"points", t.points_ms},
                                {"metric", t.metric_ms},
                                {"objects", t.objects_ms},
                                {"merge", t.merge_ms},
                                {"total", t.total_ms}}}};
  // Labels and file names may carry bytes that are not UTF-8: replace them, never throw.
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace vireloc
