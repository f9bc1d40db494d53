#include "vision_classifier/dataset.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vision_classifier
{
RenderParams randomLook(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RenderParams p;
  p.gradient = 0.12 * u(rng);
  p.gradient_deg = 360.0 * u(rng);
  p.brightness = 0.9 + 0.2 * u(rng);
  p.noise = 2.0 + 3.0 * u(rng);
  p.blur = 0.4 + 0.8 * u(rng);
  return p;
}

Scene randomScene(const Renderer& renderer, const workcell_description::ComponentTypes& types, int count,
                  std::mt19937& rng)
{
  std::vector<std::string> names;
  for (const auto& kv : types)
    names.push_back(kv.first);
  const CameraModel& cam = renderer.camera();
  // the table the camera sees, less a margin
  double x0, y0, x1, y1;
  const double margin = 40.0 * cam.fx / 1000.0;  // a component's whole outline inside the picture
  cam.pixelToTable(margin, margin, 0.0, &x0, &y0);
  cam.pixelToTable(cam.width - margin, cam.height - margin, 0.0, &x1, &y1);
  std::uniform_real_distribution<double> ux(std::min(x0, x1), std::max(x0, x1)), uy(std::min(y0, y1), std::max(y0, y1)),
      ut(0.0, 360.0);
  std::uniform_int_distribution<std::size_t> which(0, names.size() - 1);
  Scene s;
  int tries = 0;
  while (static_cast<int>(s.objects.size()) < count && tries++ < 1000)
  {
    const auto& ty = types.at(names[which(rng)]);
    const double x = ux(rng), y = uy(rng);
    bool free = true;
    for (const auto& o : s.objects)
      free = free && std::hypot(o.x - x, o.y - y) > 0.055;
    if (!free)
      continue;
    s.objects.push_back(objectOf(ty, x, y, ut(rng)));
    s.types.push_back(ty.name);
  }
  s.image = renderer.render(s.objects, {}, randomLook(rng), rng);
  return s;
}

std::vector<Sample> generate(const Renderer& renderer, const workcell_description::ComponentTypes& types,
                             unsigned seed, int images, int per_image)
{
  std::mt19937 rng(seed);
  ShapeModel none;  // blobs only: no model needed
  none.classes = { "none" };
  none.mean = { std::vector<double>(Features::names().size(), 0.0) };
  none.stddev = { std::vector<double>(Features::names().size(), 1.0) };
  const Classifier seg(none);
  std::vector<Sample> out;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int i = 0; i < images; ++i)
  {
    // half the pictures zoomed in (1 to 3 times, as if the camera were nearer): the shapes' outlines at
    // more pixels than our camera gives them, so that the model also reads other people's pictures
    CameraModel cam = renderer.camera();
    if (i % 2 == 1)
    {
      const double zoom = std::exp(std::log(3.0) * u01(rng));
      cam.fx *= zoom;
      cam.fy *= zoom;
    }
    const Renderer zoomed(cam, renderer.workcell());
    const Scene s = randomScene(zoomed, types, per_image, rng);
    const auto blobs = seg.blobs(s.image);
    for (std::size_t k = 0; k < s.objects.size(); ++k)
    {
      const auto& o = s.objects[k];
      double u, v;
      cam.project(Eigen::Vector3d(o.x, o.y, o.height), &u, &v);
      for (const auto& b : blobs)
      {
        const cv::Moments m = cv::moments(b.first);
        if (std::hypot(m.m10 / m.m00 - u, m.m01 / m.m00 - v) < 6.0 * cam.fx / renderer.camera().fx)
        {
          Sample smp;
          smp.type = s.types[k];
          smp.label = workcell_description::shapeName(types.at(s.types[k]).shape);
          smp.features = b.second;
          smp.x = o.x;
          smp.y = o.y;
          smp.theta = o.theta;
          out.push_back(smp);
          break;
        }
      }
    }
  }
  return out;
}

void writeCsv(const std::string& path, const std::vector<Sample>& samples)
{
  std::ofstream f(path);
  if (!f)
    throw std::runtime_error(path + ": cannot write");
  f << "label,type";
  for (const auto& n : Features::names())
    f << "," << n;
  f << ",x,y,theta\n";
  f.precision(9);
  for (const auto& s : samples)
  {
    f << s.label << "," << s.type;
    for (double v : s.features.values)
      f << "," << v;
    f << "," << s.x << "," << s.y << "," << s.theta << "\n";
  }
}

std::vector<Sample> readCsv(const std::string& path)
{
  std::ifstream f(path);
  if (!f)
    throw std::runtime_error(path + ": cannot read");
  std::string line;
  std::getline(f, line);
  std::vector<Sample> out;
  int n = 1;
  while (std::getline(f, line))
  {
    ++n;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ','))
      cells.push_back(cell);
    const std::size_t nf = Features::names().size();
    if (cells.size() != 2 + nf + 3)
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected " + std::to_string(5 + nf) + " columns");
    Sample s;
    s.label = cells[0];
    s.type = cells[1];
    for (std::size_t j = 0; j < nf; ++j)
      s.features.values.push_back(std::stod(cells[2 + j]));
    s.x = std::stod(cells[2 + nf]);
    s.y = std::stod(cells[3 + nf]);
    s.theta = std::stod(cells[4 + nf]);
    out.push_back(s);
  }
  return out;
}

std::string typeSetSuffix(const std::string& types_file)
{
  std::string base = types_file.substr(types_file.find_last_of('/') + 1);
  const std::string prefix = "component_types", ext = ".yaml";
  if (base.size() >= ext.size() && base.compare(base.size() - ext.size(), ext.size(), ext) == 0)
    base = base.substr(0, base.size() - ext.size());
  if (base.compare(0, prefix.size(), prefix) == 0)
    base = base.substr(prefix.size());
  else
    base = "_" + base;
  return base;
}

std::string modelFor(const std::string& dir, const std::string& types_file)
{
  const std::string own = dir + "/model" + typeSetSuffix(types_file) + ".yaml";
  return std::ifstream(own).good() ? own : dir + "/model.yaml";
}

}  // namespace vision_classifier
