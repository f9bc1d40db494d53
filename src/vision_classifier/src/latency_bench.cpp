// latency_bench: one-way latency of the same workspace description (30 detections) on LCM and on ROS,
// in the same run. One process sends at `rate` Hz, every other message on LCM and the others on ROS;
// the other process receives both and measures now minus the send time (wall clock, one machine).
// LCM is received as tlrps_node receives it: by workcell_lcm::UdpmReader (--lcm-reader direct, the
// default), or by liblcm's udpm (--lcm-reader liblcm: its own thread, then a pipe to ours).
//   latency_bench send [--count N] [--rate HZ] [--lcm-url URL]
//   latency_bench receive [--count N] [--lcm-url URL] [--lcm-reader direct|liblcm] [--json OUT.json]
#include <ros/ros.h>
#include <workcell_msgs/WorkspaceDescription.h>

#include <lcm/lcm-cpp.hpp>

#include <workcell_lcm/ros.h>
#include <workcell_lcm/udpm_reader.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

namespace
{
double wallUs()
{
  return ros::WallTime::now().toNSec() / 1e3;
}

double pct(std::vector<double> v, double p)
{
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "latency_bench", ros::init_options::AnonymousName);
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: latency_bench send|receive [--count N] [--rate HZ] [--lcm-url URL] [--json OUT]\n");
    return 2;
  }
  const std::string mode = argv[1];
  int count = 2000;
  double rate = 200.0;
  std::string url, json, reader = "direct";
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--count")
      count = std::stoi(argv[i + 1]);
    else if (a == "--rate")
      rate = std::stod(argv[i + 1]);
    else if (a == "--lcm-url")
      url = argv[i + 1];
    else if (a == "--json")
      json = argv[i + 1];
    else if (a == "--lcm-reader")
      reader = argv[i + 1];
  }
  if (reader != "direct" && reader != "liblcm")
  {
    std::fprintf(stderr, "latency_bench: --lcm-reader must be direct or liblcm, not '%s'\n", reader.c_str());
    return 2;
  }
  ros::NodeHandle nh;
  lcm::LCM lc(url);
  if (!lc.good())
  {
    std::fprintf(stderr, "latency_bench: LCM could not start\n");
    return 1;
  }
  if (mode == "send")
  {
    auto pub = nh.advertise<workcell_msgs::WorkspaceDescription>("/bench/workspace", 100);
    const ros::WallTime wait_until = ros::WallTime::now() + ros::WallDuration(10.0);
    while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < wait_until)
      ros::WallDuration(0.01).sleep();
    ros::WallDuration(0.5).sleep();
    workcell_msgs::WorkspaceDescription ws;
    workcell_msgs::Detection d;
    d.type = "cylinder";
    ws.detections.assign(30, d);
    workcell_lcm::Workspace plain = workcell_lcm::fromMsg(ws);
    for (int k = 0; k < count && ros::ok(); ++k)
    {
      ws.frame = plain.frame = k;
      const double now = wallUs();
      ws.header.stamp.fromNSec(static_cast<std::uint64_t>(now * 1e3));
      plain.utime = static_cast<std::int64_t>(now);
      const auto l = workcell_lcm::toLcm(plain, static_cast<std::int64_t>(now));
      // one path a message, alternating: neither waits for the other's send, nor the receiver's
      // threads for each other's wake-up (sent together on 2 cores, each path's figure held the other's)
      if (k % 2)
        lc.publish("BENCH_WORKSPACE", &l);
      else
        pub.publish(ws);
      ros::WallDuration(1.0 / rate).sleep();
    }
    ros::WallDuration(0.5).sleep();
    return 0;
  }
  std::mutex m;
  std::vector<double> ros_us, lcm_us;
  auto sub = nh.subscribe<workcell_msgs::WorkspaceDescription>(
      "/bench/workspace", 100, [&](const workcell_msgs::WorkspaceDescription::ConstPtr& w) {
        const double lat = wallUs() - w->header.stamp.toNSec() / 1e3;
        std::lock_guard<std::mutex> g(m);
        ros_us.push_back(lat);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  struct H
  {
    std::mutex* m;
    std::vector<double>* v;
    void record(const void* data, std::size_t size)
    {
      const double now = wallUs();
      workcell_lcm::Workspace w;  // decoded as TLRPS decodes it
      std::string why;
      if (!workcell_lcm::decodeWorkspace(data, size, &w, &why))
        return;
      std::lock_guard<std::mutex> g(*m);
      v->push_back(now - static_cast<double>(w.sent_utime));
    }
    void on(const lcm::ReceiveBuffer* rb, const std::string&)
    {
      record(rb->data, rb->data_size);
    }
  } h{ &m, &lcm_us };
  std::atomic<bool> run{ true };
  std::thread t;
  std::unique_ptr<workcell_lcm::UdpmReader> direct;
  workcell_lcm::UdpmAddress address;
  std::string why;
  if (reader == "direct")
  {
    if (!workcell_lcm::parseUdpmUrl(url, &address, &why))
    {
      std::fprintf(stderr, "latency_bench: %s\n", why.c_str());
      return 2;
    }
    direct = std::make_unique<workcell_lcm::UdpmReader>(
        address, [&](const std::string& channel, const std::uint8_t* data, std::size_t size) {
          if (channel == "BENCH_WORKSPACE")
            h.record(data, size);
        });
    if (!direct->ok())
    {
      std::fprintf(stderr, "latency_bench: %s\n", direct->why().c_str());
      return 1;
    }
  }
  else
  {
    lc.subscribe("BENCH_WORKSPACE", &H::on, &h);
    t = std::thread([&] {
      while (run)
        lc.handleTimeout(20);
    });
  }
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0 + count / 100.0);
  while (ros::ok() && ros::WallTime::now() < end)
  {
    {
      std::lock_guard<std::mutex> g(m);
      if (static_cast<int>(ros_us.size()) >= count / 2 && static_cast<int>(lcm_us.size()) >= count / 2)
        break;
    }
    ros::WallDuration(0.05).sleep();
  }
  run = false;
  if (t.joinable())
    t.join();
  if (direct)
    direct->stop();
  spinner.stop();
  std::lock_guard<std::mutex> g(m);
  std::printf("%-36s %10s %10s %8s\n", "one-way latency, 30 detections", "p50 us", "p99 us", "received");
  std::printf("%-36s %10.1f %10.1f %8zu\n", reader == "direct" ? "LCM (udpm, loopback; UdpmReader)" : "LCM (udpm, loopback; liblcm)",
              pct(lcm_us, 0.5), pct(lcm_us, 0.99), lcm_us.size());
  std::printf("%-36s %10.1f %10.1f %8zu\n", "ROS (roscpp TCPROS, nodelay)", pct(ros_us, 0.5), pct(ros_us, 0.99),
              ros_us.size());
  std::printf("LCM p50 / ROS p50: %.2f (goal: at most 0.5)\n", pct(lcm_us, 0.5) / std::max(pct(ros_us, 0.5), 1e-9));
  if (!json.empty())
  {
    std::ofstream out(json);
    out << "{\"lcm_reader\": \"" << reader << "\", \"lcm_p50_us\": " << pct(lcm_us, 0.5) << ", \"lcm_p99_us\": " << pct(lcm_us, 0.99)
        << ", \"ros_p50_us\": " << pct(ros_us, 0.5) << ", \"ros_p99_us\": " << pct(ros_us, 0.99)
        << ", \"lcm_received\": " << lcm_us.size() << ", \"ros_received\": " << ros_us.size() << "}\n";
    std::printf("written %s\n", json.c_str());
  }
  return 0;
}
