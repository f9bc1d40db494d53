// The LCM codec, no master: the workspace description to LCM and back, and packets that are
// truncated, corrupt or of another type refused with a reason (never trusted, never a crash).
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <random>
#include <thread>

#include "workcell_lcm/ros.h"

using workcell_lcm::decodeWorkspace;

namespace
{
workcell_msgs::WorkspaceDescription sample(int n)
{
  workcell_msgs::WorkspaceDescription ws;
  ws.header.stamp.fromNSec(1234567890123000ull);
  ws.frame = 42;
  for (int i = 0; i < n; ++i)
  {
    workcell_msgs::Detection d;
    d.type = i % 3 == 0 ? "cylinder" : i % 3 == 1 ? "box" : "unknown";
    d.x = 0.01 * i;
    d.y = -0.02 * i;
    d.theta = 7.5 * i;
    d.confidence = 0.5f + 0.01f * i;
    ws.detections.push_back(d);
  }
  return ws;
}

std::vector<unsigned char> encode(const workcell_lcm::workspace_description_t& w)
{
  std::vector<unsigned char> buf(w.getEncodedSize());
  EXPECT_EQ(w.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}
}  // namespace

TEST(LcmCodec, RoundTripKeepsEveryField)
{
  const auto ws = sample(30);
  const auto buf = encode(workcell_lcm::toLcm(workcell_lcm::fromMsg(ws), 99));
  workcell_lcm::workspace_description_t w;
  std::string why;
  ASSERT_TRUE(decodeWorkspace(buf.data(), buf.size(), &w, &why)) << why;
  EXPECT_EQ(w.sent_utime, 99);
  const auto back = workcell_lcm::toMsg(workcell_lcm::fromLcm(w));
  EXPECT_EQ(back.header.stamp, ws.header.stamp);
  EXPECT_EQ(back.frame, 42u);
  ASSERT_EQ(back.detections.size(), 30u);
  for (std::size_t i = 0; i < 30; ++i)
  {
    EXPECT_EQ(back.detections[i].type, ws.detections[i].type);
    EXPECT_DOUBLE_EQ(back.detections[i].x, ws.detections[i].x);
    EXPECT_DOUBLE_EQ(back.detections[i].y, ws.detections[i].y);
    EXPECT_DOUBLE_EQ(back.detections[i].theta, ws.detections[i].theta);
    EXPECT_FLOAT_EQ(back.detections[i].confidence, ws.detections[i].confidence);
  }
}

TEST(LcmCodec, EveryTruncationIsRefused)
{
  const auto buf = encode(workcell_lcm::toLcm(workcell_lcm::fromMsg(sample(5)), 0));
  for (std::size_t n = 0; n < buf.size(); ++n)
  {
    workcell_lcm::workspace_description_t w;
    std::string why;
    EXPECT_FALSE(decodeWorkspace(buf.data(), n, &w, &why)) << n << " bytes";
    EXPECT_FALSE(why.empty());
  }
}

TEST(LcmCodec, ACountThatCannotFitIsRefusedBeforeAnyAllocation)
{
  auto buf = encode(workcell_lcm::toLcm(workcell_lcm::fromMsg(sample(2)), 0));
  for (std::uint32_t n : { 0x7fffffffu, 0xffffffffu, 1000000u })
  {
    buf[28] = n >> 24;
    buf[29] = (n >> 16) & 0xff;
    buf[30] = (n >> 8) & 0xff;
    buf[31] = n & 0xff;
    workcell_lcm::workspace_description_t w;
    std::string why;
    EXPECT_FALSE(decodeWorkspace(buf.data(), buf.size(), &w, &why));
    EXPECT_NE(why.find("cannot fit"), std::string::npos) << why;
  }
}

TEST(LcmCodec, OtherTypesAndGarbageAreRefused)
{
  workcell_lcm::detection_t d;
  d.type = "box";
  std::vector<unsigned char> other(d.getEncodedSize() + 40, 0);
  d.encode(other.data(), 0, d.getEncodedSize());
  workcell_lcm::workspace_description_t w;
  std::string why;
  EXPECT_FALSE(decodeWorkspace(other.data(), other.size(), &w, &why));
  EXPECT_NE(why.find("fingerprint"), std::string::npos) << why;
  // random bytes after a valid header: the decoder may refuse them but must not crash
  std::mt19937 rng(3);
  auto good = encode(workcell_lcm::toLcm(workcell_lcm::fromMsg(sample(4)), 0));
  int refused = 0;
  for (int k = 0; k < 2000; ++k)
  {
    auto bad = good;
    for (int j = 0; j < 6; ++j)
      bad[32 + rng() % (bad.size() - 32)] = static_cast<unsigned char>(rng());
    refused += decodeWorkspace(bad.data(), bad.size(), &w, &why) ? 0 : 1;
  }
  EXPECT_GT(refused, 100) << "corrupt length fields are caught";
}

TEST(LcmCodec, TravelsOverRealMulticastOnLoopback)
{
  lcm::LCM sender("udpm://239.255.76.67:7669?ttl=0"), receiver("udpm://239.255.76.67:7669?ttl=0");
  ASSERT_TRUE(sender.good() && receiver.good());
  int got = 0;
  std::string why;
  workcell_lcm::workspace_description_t last;
  struct Handler
  {
    int* got;
    workcell_lcm::workspace_description_t* last;
    std::string* why;
    void on(const lcm::ReceiveBuffer* rb, const std::string&)
    {
      if (decodeWorkspace(rb->data, rb->data_size, last, why))
        ++*got;
    }
  } h{ &got, &last, &why };
  receiver.subscribe("VISION_WORKSPACE_TEST", &Handler::on, &h);
  const auto l = workcell_lcm::toLcm(workcell_lcm::fromMsg(sample(30)), 7);
  for (int k = 0; k < 50 && got == 0; ++k)
  {
    sender.publish("VISION_WORKSPACE_TEST", &l);
    receiver.handleTimeout(100);
  }
  ASSERT_GT(got, 0) << why;
  EXPECT_EQ(last.num_detections, 30);
  EXPECT_EQ(last.sent_utime, 7);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
