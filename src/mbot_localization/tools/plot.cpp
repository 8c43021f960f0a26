#include "plot.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace mbot_localization {

namespace {
struct Box {
  double x0, x1, y0, y1;
};
Box bounds(const std::vector<const PlotSeries*>& s, bool equal) {
  Box b{std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
        -std::numeric_limits<double>::max()};
  for (const PlotSeries* p : s) {
    for (size_t i = 0; i < p->x.size(); ++i) {
      b.x0 = std::min(b.x0, p->x[i]);
      b.x1 = std::max(b.x1, p->x[i]);
      b.y0 = std::min(b.y0, p->y[i]);
      b.y1 = std::max(b.y1, p->y[i]);
    }
  }
  if (b.x0 > b.x1) b = {0, 1, 0, 1};
  if (b.x1 - b.x0 < 1e-9) b.x1 = b.x0 + 1;
  if (b.y1 - b.y0 < 1e-9) b.y1 = b.y0 + 1;
  if (equal) {
    const double w = std::max(b.x1 - b.x0, b.y1 - b.y0);
    const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
    b = {cx - 0.5 * w, cx + 0.5 * w, cy - 0.5 * w, cy + 0.5 * w};
  }
  return b;
}
void drawPanel(cv::Mat& img, const cv::Rect& r, const std::vector<const PlotSeries*>& s,
               const std::vector<cv::Scalar>& colours, bool equal, const std::string& xlabel, const std::string& ylabel) {
  const Box b = bounds(s, equal);
  cv::rectangle(img, r, cv::Scalar(0, 0, 0), 1);
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(r.x + (x - b.x0) / (b.x1 - b.x0) * r.width),
                     static_cast<int>(r.y + r.height - (y - b.y0) / (b.y1 - b.y0) * r.height));
  };
  for (size_t k = 0; k < s.size(); ++k) {
    for (size_t i = 1; i < s[k]->x.size(); ++i) {
      cv::line(img, px(s[k]->x[i - 1], s[k]->y[i - 1]), px(s[k]->x[i], s[k]->y[i]), colours[k], 1, cv::LINE_AA);
    }
    cv::putText(img, s[k]->label, cv::Point(r.x + 10, r.y + 20 + 20 * static_cast<int>(k)), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                colours[k], 1, cv::LINE_AA);
  }
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%s [%.2f, %.2f]", xlabel.c_str(), b.x0, b.x1);
  cv::putText(img, buf, cv::Point(r.x, r.y + r.height + 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1);
  std::snprintf(buf, sizeof(buf), "%s [%.3f, %.3f]", ylabel.c_str(), b.y0, b.y1);
  cv::putText(img, buf, cv::Point(r.x, r.y - 6), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1);
}
}  // namespace

void plotTrajectoryAndError(const std::string& path, const std::string& title, const PlotSeries& estimate,
                            const PlotSeries& reference, const PlotSeries& error, const std::string& error_unit) {
  cv::Mat img(640, 1280, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, cv::Point(20, 24), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  drawPanel(img, cv::Rect(40, 60, 540, 540), {&reference, &estimate}, {cv::Scalar(0, 160, 0), cv::Scalar(200, 0, 0)}, true,
            "x [m]", "y [m]");
  drawPanel(img, cv::Rect(680, 60, 560, 540), {&error}, {cv::Scalar(0, 0, 200)}, false, "t [s]", error_unit);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write plot '" + path + "'");
}

}  // namespace mbot_localization
