// The vision pipeline with real parts: arm_sim's ground truth, rendered by camera_sim, classified by
// classifier_node, arrives on /vision/workspace and on LCM (real multicast on loopback) as the same
// frames, and matches the ground truth. Garbage on the LCM channel does not stop tlrps_node, which
// reads it: after 300 bad packets a new subscriber still gets its full update of every object.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <workcell_msgs/SimState.h>
#include <workcell_msgs/WorkspaceDescription.h>
#include <workcell_msgs/WorldUpdate.h>

#include <lcm/lcm-cpp.hpp>

#include <workcell_lcm/ros.h>

#include <atomic>
#include <map>
#include <mutex>
#include <random>
#include <thread>

namespace
{
std::string lcm_url;

struct Seen
{
  std::mutex m;
  std::map<std::uint32_t, workcell_msgs::WorkspaceDescription> ros, lcm;
  workcell_msgs::SimState truth;
};

void spinFor(double seconds)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end)
  {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
}
}  // namespace

TEST(VisionPipeline, CameraToRosAndLcmAgreeWithTheGroundTruth)
{
  ros::NodeHandle nh;
  Seen seen;
  auto ros_sub = nh.subscribe<workcell_msgs::WorkspaceDescription>(
      "/vision/workspace", 50, [&](const workcell_msgs::WorkspaceDescription::ConstPtr& m) {
        std::lock_guard<std::mutex> l(seen.m);
        seen.ros[m->frame] = *m;
      });
  auto truth_sub = nh.subscribe<workcell_msgs::SimState>("/sim/objects", 1, [&](const workcell_msgs::SimState::ConstPtr& m) {
    std::lock_guard<std::mutex> l(seen.m);
    seen.truth = *m;
  });
  // TLRPS's first full update comes once the arm is home and pictures were taken there: frames
  // stamped after it show no arm passing over an object (a box cut by a link's shadow can look like
  // a triangle: a fresh clone of 3018a4c failed that way once, the arm homing over box-4)
  ros::Time home_since;
  auto update_sub = nh.subscribe<workcell_msgs::WorldUpdate>("/tlrps/update", 10,
                                                             [&](const workcell_msgs::WorldUpdate::ConstPtr& u) {
                                                               std::lock_guard<std::mutex> l(seen.m);
                                                               if (u->full && home_since.isZero())
                                                                 home_since = u->header.stamp;
                                                             });
  auto latest_at_home = [&]() -> const workcell_msgs::WorkspaceDescription* {
    if (home_since.isZero())
      return nullptr;
    for (auto it = seen.ros.rbegin(); it != seen.ros.rend(); ++it)
      if (it->second.header.stamp > home_since)
        return &it->second;
    return nullptr;
  };
  lcm::LCM lc(lcm_url);
  ASSERT_TRUE(lc.good());
  struct Handler
  {
    Seen* seen;
    void on(const lcm::ReceiveBuffer* rb, const std::string&)
    {
      workcell_lcm::Workspace w;
      std::string why;
      if (!workcell_lcm::decodeWorkspace(rb->data, rb->data_size, &w, &why))
        return;
      std::lock_guard<std::mutex> l(seen->m);
      seen->lcm[w.frame] = workcell_lcm::toMsg(w);
    }
  } h{ &seen };
  lc.subscribe("VISION_WORKSPACE", &Handler::on, &h);
  std::atomic<bool> run{ true };
  std::thread t([&] {
    while (run)
      lc.handleTimeout(50);
  });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() && ros::WallTime::now() < deadline)
  {
    spinFor(0.2);
    std::lock_guard<std::mutex> l(seen.m);
    if (seen.ros.size() >= 10 && seen.lcm.size() >= 10 && !seen.truth.objects.empty() && latest_at_home())
      break;
  }
  run = false;
  t.join();
  std::lock_guard<std::mutex> l(seen.m);
  ASSERT_GE(seen.ros.size(), 10u);
  ASSERT_GE(seen.lcm.size(), 10u);
  // the same frames carry the same detections on both paths
  int common = 0;
  for (const auto& kv : seen.lcm)
  {
    const auto it = seen.ros.find(kv.first);
    if (it == seen.ros.end())
      continue;
    ++common;
    ASSERT_EQ(kv.second.detections.size(), it->second.detections.size()) << "frame " << kv.first;
    for (std::size_t i = 0; i < kv.second.detections.size(); ++i)
    {
      EXPECT_EQ(kv.second.detections[i].type, it->second.detections[i].type);
      EXPECT_DOUBLE_EQ(kv.second.detections[i].x, it->second.detections[i].x);
    }
    EXPECT_EQ(kv.second.header.stamp, it->second.header.stamp);
  }
  EXPECT_GE(common, 5);
  // the latest frame taken with the arm home against the ground truth: every named detection is an
  // object of that type where it is, and most objects are seen
  const workcell_msgs::WorkspaceDescription* home = latest_at_home();
  ASSERT_TRUE(home != nullptr) << "no frame after TLRPS's first full update within 60 s";
  const auto& last = *home;
  int matched = 0;
  for (const auto& d : last.detections)
  {
    if (d.type == "unknown")
      continue;
    bool found = false;
    for (const auto& o : seen.truth.objects)
      found = found || (o.type == d.type && std::hypot(o.x - d.x, o.y - d.y) < 0.003);
    EXPECT_TRUE(found) << d.type << " at " << d.x << ", " << d.y << " is no such object";
    matched += found ? 1 : 0;
  }
  EXPECT_GE(matched, 6) << "of " << seen.truth.objects.size() << " objects";
}

TEST(VisionPipeline, GarbageOnTheLcmChannelDoesNotStopTheReceiver)
{
  lcm::LCM lc(lcm_url);
  ASSERT_TRUE(lc.good());
  std::mt19937 rng(1);
  workcell_msgs::WorkspaceDescription ws;
  ws.frame = 1;
  workcell_msgs::Detection d;
  d.type = "box";
  ws.detections.assign(3, d);
  const auto good = workcell_lcm::toLcm(workcell_lcm::fromMsg(ws), 0);
  std::vector<unsigned char> buf(good.getEncodedSize());
  good.encode(buf.data(), 0, static_cast<int>(buf.size()));
  for (int k = 0; k < 300; ++k)
  {
    std::vector<unsigned char> bad;
    if (k % 3 == 0)
      bad.assign(buf.begin(), buf.begin() + static_cast<long>(rng() % buf.size()));  // truncated
    else if (k % 3 == 1)
    {
      bad = buf;
      for (int j = 0; j < 4; ++j)
        bad[28 + rng() % (bad.size() - 28)] = static_cast<unsigned char>(rng());  // corrupt lengths
      bad[28] = 0x7f;
    }
    else
      for (int j = 0; j < 64; ++j)
        bad.push_back(static_cast<unsigned char>(rng()));  // noise
    lc.publish("VISION_WORKSPACE", bad.data(), static_cast<unsigned>(bad.size()));
  }
  // tlrps_node is alive and still reads good frames: a new subscriber gets a full update of objects
  ros::NodeHandle nh;
  workcell_msgs::WorldUpdate::ConstPtr full;
  auto sub = nh.subscribe<workcell_msgs::WorldUpdate>("/tlrps/update", 10, [&](const workcell_msgs::WorldUpdate::ConstPtr& u) {
    if (u->full)
      full = u;
  });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && !full && ros::WallTime::now() < deadline)
    spinFor(0.1);
  ASSERT_TRUE(full) << "no full update: tlrps_node is not answering";
  EXPECT_GE(full->changes.size(), 7u) << "the workcell and the objects it sees";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vision_rostest");
  ros::NodeHandle pnh("~");
  pnh.param("lcm_url", lcm_url, std::string());
  return RUN_ALL_TESTS();
}
