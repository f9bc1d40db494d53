#include "vision_classifier/render.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vision_classifier
{
namespace
{
const double DEG = M_PI / 180.0;
}

std::vector<cv::Point2d> outlineOf(const workcell_description::ComponentType& ty)
{
  std::vector<cv::Point2d> pts;
  for (const auto& p : ty.outline())  // as the plant's Bullet shape: a triangle's vertex at theta
    pts.emplace_back(p.first, p.second);
  return pts;
}

RenderObject objectOf(const workcell_description::ComponentType& ty, double x, double y, double theta, double z)
{
  RenderObject o;
  o.outline = outlineOf(ty);
  o.height = ty.height();
  o.x = x;
  o.y = y;
  o.theta = theta;
  o.z = z;
  return o;
}

Renderer::Renderer(const CameraModel& camera, const workcell_description::Workcell& wc) : camera_(camera), workcell_(wc)
{
  // the bin's walls, as scene.cpp builds them: between and around the compartments
  const double lx = wc.cols * wc.pitch_x, ly = wc.rows * wc.pitch_y;
  const double wx = std::max(wc.pitch_x - wc.size_x, 0.002), wy = std::max(wc.pitch_y - wc.size_y, 0.002);
  const double c = std::cos(wc.theta * DEG), s = std::sin(wc.theta * DEG);
  auto wall = [&](double u, double v, double sx, double sy) {
    RenderObject w;
    w.outline = { { -sx / 2, -sy / 2 }, { sx / 2, -sy / 2 }, { sx / 2, sy / 2 }, { -sx / 2, sy / 2 } };
    w.height = wc.depth;
    w.x = wc.x + c * u - s * v;
    w.y = wc.y + s * u + c * v;
    w.theta = wc.theta;
    walls_.push_back(w);
  };
  for (int i = 0; i <= wc.cols; ++i)
    wall(-lx / 2.0 + i * wc.pitch_x, 0.0, wx, ly + wy);
  for (int j = 0; j <= wc.rows; ++j)
    wall(0.0, -ly / 2.0 + j * wc.pitch_y, lx + wx, wy);
}

void Renderer::prism(cv::Mat& img, const std::vector<Eigen::Vector3d>& bottom, double height, double top_shade,
                     double side_shade) const
{
  std::vector<cv::Point> top_px, all_px;
  for (const auto& p : bottom)
  {
    double u, v;
    if (camera_.project(p, &u, &v))
      all_px.emplace_back(cvRound(u * 16), cvRound(v * 16));
    if (camera_.project(p + Eigen::Vector3d(0, 0, height), &u, &v))
    {
      top_px.emplace_back(cvRound(u * 16), cvRound(v * 16));
      all_px.push_back(top_px.back());
    }
  }
  if (top_px.size() < 3)
    return;
  // the visible sides: the silhouette of top and bottom; then the top face over it
  std::vector<cv::Point> hull;
  cv::convexHull(all_px, hull);
  cv::fillConvexPoly(img, hull, cv::Scalar(side_shade), cv::LINE_AA, 4);
  std::vector<cv::Point> top_hull;
  cv::convexHull(top_px, top_hull);
  cv::fillConvexPoly(img, top_hull, cv::Scalar(top_shade), cv::LINE_AA, 4);
}

cv::Mat Renderer::render(const std::vector<RenderObject>& objects, const std::vector<RenderSolid>& arm,
                         const RenderParams& p, std::mt19937& rng) const
{
  cv::Mat img(camera_.height, camera_.width, CV_8U, cv::Scalar(p.table));  // shapes antialiased in 8 bits
  auto draw = [&](const RenderObject& o, double top, double side) {
    const double c = std::cos(o.theta * DEG), s = std::sin(o.theta * DEG);
    std::vector<Eigen::Vector3d> bottom;
    for (const auto& q : o.outline)
      bottom.emplace_back(o.x + c * q.x - s * q.y, o.y + s * q.x + c * q.y, o.z);
    prism(img, bottom, o.height, top, side);
  };
  for (const auto& w : walls_)
    draw(w, p.wall_top, p.wall_side);
  // lower objects first, so that a stacked one covers the one below
  std::vector<const RenderObject*> order;
  for (const auto& o : objects)
    order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](const RenderObject* a, const RenderObject* b) {
    return a->z + a->height < b->z + b->height;
  });
  for (const auto* o : order)
    draw(*o, p.top, p.side);
  // the arm above everything: each link's box, its eight corners' silhouette
  for (const auto& l : arm)
  {
    std::vector<cv::Point> px;
    for (int k = 0; k < 8; ++k)
    {
      const Eigen::Vector3d corner((k & 1 ? 0.5 : -0.5) * l.size.x(), (k & 2 ? 0.5 : -0.5) * l.size.y(),
                                   (k & 4 ? 0.5 : -0.5) * l.size.z());
      double u, v;
      if (camera_.project(l.pose * corner, &u, &v))
        px.emplace_back(cvRound(u * 16), cvRound(v * 16));
    }
    if (px.size() < 3)
      continue;
    std::vector<cv::Point> hull;
    cv::convexHull(px, hull);
    cv::fillConvexPoly(img, hull, cv::Scalar(p.arm), cv::LINE_AA, 4);
  }
  img.convertTo(img, CV_32F);
  // lighting: overall brightness and a gradient across the picture
  const double gx = std::cos(p.gradient_deg * DEG), gy = std::sin(p.gradient_deg * DEG);
  for (int v = 0; v < img.rows; ++v)
  {
    float* row = img.ptr<float>(v);
    for (int u = 0; u < img.cols; ++u)
    {
      const double t = ((u - camera_.cx) / camera_.width * gx + (v - camera_.cy) / camera_.height * gy) * 2.0;
      row[u] = static_cast<float>(row[u] * p.brightness * (1.0 + p.gradient * t));
    }
  }
  if (p.blur > 0.0)
    cv::GaussianBlur(img, img, cv::Size(0, 0), p.blur);
  if (p.noise > 0.0)
  {
    cv::Mat n(img.size(), CV_32F);
    cv::theRNG().state = rng();
    cv::randn(n, 0.0, p.noise);
    img += n;
  }
  cv::Mat out;
  img.convertTo(out, CV_8U);  // saturates to 0..255
  return out;
}

}  // namespace vision_classifier
