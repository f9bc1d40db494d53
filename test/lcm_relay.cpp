// lcm_relay: a lossy link between two LCM multicast groups, for the tests (test/lcm_loss.test): every
// packet on ~channel from ~from_url goes on to ~to_url, except every ~drop_every-th one and all of those
// that come within ~burst_for seconds (ROS time) from ~burst_at. Both sides are real LCM multicast;
// what it dropped and passed goes out on /lcm_relay/stats (std_msgs/String, once a second).
#include <lcm/lcm-cpp.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <string>

namespace
{
struct Relay
{
  lcm::LCM* out = nullptr;
  int drop_every = 5;
  double burst_at = -1.0, burst_for = 0.0;
  unsigned long received = 0, dropped = 0, in_burst = 0;

  void onPacket(const lcm::ReceiveBuffer* rb, const std::string& channel)
  {
    ++received;
    const double now = ros::Time::now().toSec();
    const bool burst = burst_at >= 0.0 && now >= burst_at && now < burst_at + burst_for;
    if (burst || (drop_every > 0 && received % drop_every == 0))
    {
      ++dropped;
      in_burst += burst ? 1 : 0;
      return;
    }
    out->publish(channel, rb->data, rb->data_size);
  }
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "lcm_relay");
  ros::NodeHandle nh, pnh("~");
  std::string from, to, channel = "VISION_WORKSPACE";
  Relay relay;
  pnh.param("from_url", from, from);
  pnh.param("to_url", to, to);
  pnh.param("channel", channel, channel);
  pnh.param("drop_every", relay.drop_every, relay.drop_every);
  pnh.param("burst_at", relay.burst_at, relay.burst_at);
  pnh.param("burst_for", relay.burst_for, relay.burst_for);
  if (from.empty() || to.empty() || from == to)
  {
    ROS_FATAL("lcm_relay: ~from_url and ~to_url must be given and differ");
    return 1;
  }
  lcm::LCM in(from), out(to);
  if (!in.good() || !out.good())
  {
    ROS_FATAL("lcm_relay: LCM could not start on %s or %s", from.c_str(), to.c_str());
    return 1;
  }
  relay.out = &out;
  in.subscribe(channel, &Relay::onPacket, &relay);
  ros::Publisher stats = nh.advertise<std_msgs::String>("/lcm_relay/stats", 1, true);
  ROS_INFO("lcm_relay: %s -> %s on %s, dropping every %d-th packet and %.1f s from %.1f s", from.c_str(), to.c_str(),
           channel.c_str(), relay.drop_every, relay.burst_for, relay.burst_at);
  ros::WallTime last;
  while (ros::ok())
  {
    in.handleTimeout(50);
    ros::spinOnce();
    if ((ros::WallTime::now() - last).toSec() >= 1.0)
    {
      last = ros::WallTime::now();
      std_msgs::String s;
      s.data = "received " + std::to_string(relay.received) + " dropped " + std::to_string(relay.dropped) +
               " in_burst " + std::to_string(relay.in_burst);
      stats.publish(s);
    }
  }
  return 0;
}
