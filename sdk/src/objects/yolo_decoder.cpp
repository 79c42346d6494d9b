#include "objects/yolo_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <opencv2/dnn.hpp>

namespace vireloc::internal {

Letterbox ComputeLetterbox(int width_px, int height_px, int input_width_px, int input_height_px) {
  Letterbox l;
  l.scale = std::min(static_cast<double>(input_width_px) / width_px,
                     static_cast<double>(input_height_px) / height_px);
  l.resized_width_px = std::clamp(static_cast<int>(std::lround(width_px * l.scale)), 1, input_width_px);
  l.resized_height_px = std::clamp(static_cast<int>(std::lround(height_px * l.scale)), 1, input_height_px);
  l.pad_x_px = (input_width_px - l.resized_width_px) / 2;
  l.pad_y_px = (input_height_px - l.resized_height_px) / 2;
  return l;
}

Result<std::vector<RawDetection>> DecodeYoloOutput(const float* data, int rows, int cols,
                                                   int num_classes, YoloLayout layout,
                                                   double confidence_threshold) {
  const bool fits_v5 = cols == 5 + num_classes;
  const bool fits_v8 = rows == 4 + num_classes;
  if (layout == YoloLayout::kAuto) {
    if (fits_v5 && fits_v8) {
      layout = cols > rows ? YoloLayout::kYoloV8 : YoloLayout::kYoloV5;
    } else if (fits_v8) {
      layout = YoloLayout::kYoloV8;
    } else if (fits_v5) {
      layout = YoloLayout::kYoloV5;
    }
  }
  const std::string shape = "[" + std::to_string(rows) + ", " + std::to_string(cols) + "]";
  if ((layout == YoloLayout::kYoloV5 && !fits_v5) || (layout == YoloLayout::kYoloV8 && !fits_v8) ||
      layout == YoloLayout::kAuto) {
    return Status::Error("YOLO output " + shape + " fits neither [N, 5 + " +
                         std::to_string(num_classes) + "] (v5) nor [4 + " +
                         std::to_string(num_classes) + ", N] (v8) for the labels given");
  }
  const bool v8 = layout == YoloLayout::kYoloV8;
  const int candidates = v8 ? cols : rows;
  // Element `field` of candidate `n`, whichever way the tensor is laid out.
  auto at = [&](int n, int field) { return v8 ? data[field * cols + n] : data[n * cols + field]; };
  std::vector<RawDetection> out;
  for (int n = 0; n < candidates; ++n) {
    const double objectness = v8 ? 1.0 : at(n, 4);
    const int first_class = v8 ? 4 : 5;
    int best = 0;
    double best_score = -1.0;
    for (int c = 0; c < num_classes; ++c) {
      const double s = at(n, first_class + c);
      if (s > best_score) {
        best_score = s;
        best = c;
      }
    }
    const double confidence = objectness * best_score;
    if (!(confidence >= confidence_threshold)) continue;
    const double cx = at(n, 0), cy = at(n, 1), w = at(n, 2), h = at(n, 3);
    if (!(w > 0) || !(h > 0) || !std::isfinite(cx) || !std::isfinite(cy)) continue;
    out.push_back(RawDetection{best, confidence, BoxPx{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2}});
  }
  return out;
}

std::vector<RawDetection> ClasswiseNms(const std::vector<RawDetection>& detections,
                                       double iou_threshold, int max_detections) {
  std::map<int, std::vector<int>> by_class;
  for (int i = 0; i < static_cast<int>(detections.size()); ++i) {
    by_class[detections[i].class_index].push_back(i);
  }
  std::vector<RawDetection> kept;
  for (const auto& [class_index, members] : by_class) {
    std::vector<cv::Rect2d> boxes;
    std::vector<float> scores;
    for (int i : members) {
      const BoxPx& b = detections[i].box;
      boxes.emplace_back(b.x_min_px, b.y_min_px, b.width_px(), b.height_px());
      scores.push_back(static_cast<float>(detections[i].confidence));
    }
    std::vector<int> survivors;
    cv::dnn::NMSBoxes(boxes, scores, 0.0f, static_cast<float>(iou_threshold), survivors);
    for (int s : survivors) kept.push_back(detections[members[s]]);
  }
  std::stable_sort(kept.begin(), kept.end(), [](const RawDetection& a, const RawDetection& b) {
    return a.confidence > b.confidence;
  });
  if (static_cast<int>(kept.size()) > max_detections) kept.resize(max_detections);
  return kept;
}

BoxPx UndoLetterbox(const BoxPx& b, const Letterbox& l, int width_px, int height_px) {
  // YOLO boxes use edge coordinates (the input spans [0, size]); ours put pixel
  // centres on integers, so an edge at e_img = x + 0.5 is e_net = e_img * s + pad.
  auto x = [&](double v) { return (v - l.pad_x_px) / l.scale - 0.5; };
  auto y = [&](double v) { return (v - l.pad_y_px) / l.scale - 0.5; };
  return ClipToImage(BoxPx{x(b.x_min_px), y(b.y_min_px), x(b.x_max_px), y(b.y_max_px)}, width_px,
                     height_px);
}

Result<std::vector<std::string>> ReadLabels(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::Error(path + ": cannot open the labels file");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) {
      line.pop_back();
    }
    lines.push_back(line);
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) {
      return Status::Error(path + ": line " + std::to_string(i + 1) +
                           " is empty: every class needs a name");
    }
  }
  if (lines.empty()) return Status::Error(path + ": no labels (one class name per line)");
  return lines;
}

}  // namespace vireloc::internal
