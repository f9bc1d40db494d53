// classify_image: classifies the shapes in a picture file, no ROS master needed.
//   rosrun vision_classifier classify_image FILE [--json] [--annotate OUT.png] [--camera camera.yaml]
//          [--types component_types.yaml] [--model model.yaml] [--threshold N]
// One line per detection: type, x, y, theta (degrees), confidence. Without --camera the position is
// the pixel (u v) and theta is counter-clockwise in the image; with it, metres and degrees in the
// table frame. Light shapes on a dark ground or dark on light: the polarity is read from the border.
#include "vision_classifier/classifier.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <string>

using namespace vision_classifier;

namespace
{
std::string jsonString(const std::string& s)
{
  std::string o = "\"";
  for (char c : s)
    o += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return o + "\"";
}
}  // namespace

int main(int argc, char** argv)
{
  std::string file, annotate, camera_file, model_file = VISION_DATA_DIR "/model.yaml";
  std::string types_file = DESCRIPTION_DIR "/config/component_types.yaml";
  bool json = false;
  DetectorParams params;
  params.threshold = 0;  // Otsu: any reasonable picture
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "classify_image: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--json")
      json = true;
    else if (a == "--annotate")
      annotate = next();
    else if (a == "--camera")
      camera_file = next();
    else if (a == "--types")
      types_file = next();
    else if (a == "--model")
      model_file = next();
    else if (a == "--threshold")
      params.threshold = std::stoi(next());
    else if (a == "-h" || a == "--help" || (!a.empty() && a[0] == '-'))
    {
      std::fprintf(stderr, "usage: classify_image FILE [--json] [--annotate OUT.png] [--camera camera.yaml] "
                           "[--types component_types.yaml] [--model model.yaml] [--threshold N]\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
    else
      file = a;
  }
  if (file.empty())
  {
    std::fprintf(stderr, "classify_image: no image file given (see --help)\n");
    return 2;
  }
  const cv::Mat img = cv::imread(file, cv::IMREAD_GRAYSCALE);
  if (img.empty())
  {
    std::fprintf(stderr, "classify_image: %s: not an image OpenCV can read\n", file.c_str());
    return 1;
  }
  std::vector<ShapeDetection> dets;
  bool table = false;
  try
  {
    const Classifier classifier(ShapeModel::load(model_file), params);
    if (!camera_file.empty())
    {
      const CameraModel cam = CameraModel::fromFile(camera_file);
      if (cam.width != img.cols || cam.height != img.rows)
        std::fprintf(stderr, "classify_image: warning: the calibration is for %dx%d, the image is %dx%d\n", cam.width,
                     cam.height, img.cols, img.rows);
      dets = classifier.detect(img, cam, workcell_description::loadComponentTypes(types_file));
      table = true;
    }
    else
      dets = classifier.detect(img);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "classify_image: %s\n", e.what());
    return 1;
  }
  if (json)
  {
    std::printf("{\"image\": %s, \"units\": \"%s\", \"detections\": [", jsonString(file).c_str(),
                table ? "table" : "pixels");
    for (std::size_t i = 0; i < dets.size(); ++i)
    {
      const auto& d = dets[i];
      std::printf("%s{\"type\": %s, \"x\": %.6g, \"y\": %.6g, \"theta\": %.2f, \"confidence\": %.3f}",
                  i ? ", " : "", jsonString(d.type).c_str(), table ? d.x : d.u, table ? d.y : d.v, d.theta,
                  d.confidence);
    }
    std::printf("]}\n");
  }
  else
    for (const auto& d : dets)
      if (table)
        std::printf("%-9s %8.4f %8.4f %7.1f %5.2f\n", d.type.c_str(), d.x, d.y, d.theta, d.confidence);
      else
        std::printf("%-9s %8.1f %8.1f %7.1f %5.2f\n", d.type.c_str(), d.u, d.v, d.theta, d.confidence);
  if (!annotate.empty())
  {
    cv::Mat out;
    cv::cvtColor(img, out, cv::COLOR_GRAY2BGR);
    for (const auto& d : dets)
    {
      const cv::Scalar colour = d.type == "unknown" ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 0);
      cv::drawContours(out, std::vector<std::vector<cv::Point>>{ d.contour }, 0, colour, 1);
      char label[64];
      std::snprintf(label, sizeof label, "%s %.0f", d.type.c_str(), d.theta);
      cv::putText(out, label, cv::Point(static_cast<int>(d.u) - 20, static_cast<int>(d.v)), cv::FONT_HERSHEY_SIMPLEX,
                  0.35, colour, 1, cv::LINE_AA);
    }
    if (!cv::imwrite(annotate, out))
    {
      std::fprintf(stderr, "classify_image: cannot write %s\n", annotate.c_str());
      return 1;
    }
  }
  return 0;
}
