// UdpmReader: LCM udpm URLs, the packet protocol (hand-made datagrams), and messages that liblcm
// publishes over real multicast on loopback, read beside a liblcm subscriber. No master.
#include <gtest/gtest.h>

#include <lcm/lcm.h>
#include <workcell_lcm/udpm_reader.h>

#include <chrono>
#include <mutex>
#include <thread>

using workcell_lcm::parseUdpmUrl;
using workcell_lcm::UdpmAddress;
using workcell_lcm::UdpmAssembler;
using workcell_lcm::UdpmReader;

namespace
{
std::vector<std::uint8_t> be32(std::uint32_t v)
{
  return { std::uint8_t(v >> 24), std::uint8_t(v >> 16), std::uint8_t(v >> 8), std::uint8_t(v) };
}
std::vector<std::uint8_t> be16(std::uint16_t v)
{
  return { std::uint8_t(v >> 8), std::uint8_t(v) };
}
void append(std::vector<std::uint8_t>* out, const std::vector<std::uint8_t>& more)
{
  out->insert(out->end(), more.begin(), more.end());
}
std::vector<std::uint8_t> shortPacket(std::uint32_t seqno, const std::string& channel, const std::string& payload)
{
  std::vector<std::uint8_t> p = be32(0x4c433032);
  append(&p, be32(seqno));
  p.insert(p.end(), channel.begin(), channel.end());
  p.push_back(0);
  p.insert(p.end(), payload.begin(), payload.end());
  return p;
}
// fragment `no` of `count` of a message of `size` bytes; the first carries the channel
std::vector<std::uint8_t> fragment(std::uint32_t seqno, std::uint32_t size, std::uint32_t offset, std::uint16_t no,
                                   std::uint16_t count, const std::string& channel, const std::string& data)
{
  std::vector<std::uint8_t> p = be32(0x4c433033);
  append(&p, be32(seqno));
  append(&p, be32(size));
  append(&p, be32(offset));
  append(&p, be16(no));
  append(&p, be16(count));
  if (no == 0)
  {
    p.insert(p.end(), channel.begin(), channel.end());
    p.push_back(0);
  }
  p.insert(p.end(), data.begin(), data.end());
  return p;
}

struct Got
{
  std::mutex m;
  std::vector<std::pair<std::string, std::string>> messages;
  UdpmAssembler::Handler handler()
  {
    return [this](const std::string& channel, const std::uint8_t* d, std::size_t n) {
      std::lock_guard<std::mutex> g(m);
      messages.emplace_back(channel, std::string(reinterpret_cast<const char*>(d), n));
    };
  }
  std::size_t size()
  {
    std::lock_guard<std::mutex> g(m);
    return messages.size();
  }
};

int testPort()
{
  return 21000 + static_cast<int>(::getpid() % 20000);
}
}  // namespace

TEST(UdpmUrl, DefaultsOptionsAndWhatIsRefused)
{
  UdpmAddress a;
  std::string why;
  ::unsetenv("LCM_DEFAULT_URL");
  ASSERT_TRUE(parseUdpmUrl("", &a, &why)) << why;
  EXPECT_EQ(a.group, "239.255.76.67");
  EXPECT_EQ(a.port, 7667);
  ASSERT_TRUE(parseUdpmUrl("udpm://239.255.76.70:7701?ttl=0&recv_buf_size=2097152", &a, &why)) << why;
  EXPECT_EQ(a.group, "239.255.76.70");
  EXPECT_EQ(a.port, 7701);
  EXPECT_EQ(a.recv_buf_size, 2097152);
  ::setenv("LCM_DEFAULT_URL", "udpm://239.1.2.3:9000", 1);
  ASSERT_TRUE(parseUdpmUrl("", &a, &why)) << why;
  EXPECT_EQ(a.group, "239.1.2.3");
  EXPECT_EQ(a.port, 9000);
  ::unsetenv("LCM_DEFAULT_URL");
  for (const std::string bad : { "file:///tmp/log.lcm", "memq://", "udpm://239.255.76.67:0", "udpm://239.255.76.67:70000",
                                 "udpm://239.255.76.67:x", "udpm://10.0.0.1:7667", "udpm://nowhere:7667",
                                 "udpm://239.255.76.67:7667?colour=red" })
  {
    why.clear();
    EXPECT_FALSE(parseUdpmUrl(bad, &a, &why)) << bad;
    EXPECT_FALSE(why.empty()) << bad;
  }
}

TEST(UdpmAssembler, AShortMessageAndFragmentsInAnyOrderAreWholeMessagesOnce)
{
  Got got;
  UdpmAssembler asm_(got.handler());
  const auto s = shortPacket(1, "VISION_WORKSPACE", "hello");
  asm_.add(s.data(), s.size(), 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got.messages[0].first, "VISION_WORKSPACE");
  EXPECT_EQ(got.messages[0].second, "hello");
  // "abcdefghij" in three fragments, the last first, one twice
  const auto f0 = fragment(2, 10, 0, 0, 3, "BIG", "abc"), f1 = fragment(2, 10, 3, 1, 3, "", "defg"),
             f2 = fragment(2, 10, 7, 2, 3, "", "hij");
  asm_.add(f2.data(), f2.size(), 1);
  asm_.add(f0.data(), f0.size(), 1);
  asm_.add(f0.data(), f0.size(), 1);
  EXPECT_EQ(got.size(), 1u) << "not whole yet";
  asm_.add(f1.data(), f1.size(), 1);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got.messages[1].first, "BIG");
  EXPECT_EQ(got.messages[1].second, "abcdefghij");
  asm_.add(f1.data(), f1.size(), 1);  // a late copy starts a message that never ends: nothing handed on
  EXPECT_EQ(got.size(), 2u);
  EXPECT_EQ(asm_.counts().malformed, 0u);
  // two senders' fragments interleaved are two messages
  const auto x0 = fragment(7, 4, 0, 0, 2, "X", "12"), x1 = fragment(7, 4, 2, 1, 2, "", "34");
  const auto y0 = fragment(7, 4, 0, 0, 2, "Y", "ab"), y1 = fragment(7, 4, 2, 1, 2, "", "cd");
  asm_.add(x0.data(), x0.size(), 2);
  asm_.add(y0.data(), y0.size(), 3);
  asm_.add(y1.data(), y1.size(), 3);
  asm_.add(x1.data(), x1.size(), 2);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got.messages[2].second, "abcd");
  EXPECT_EQ(got.messages[3].second, "1234");
}

TEST(UdpmAssembler, GarbageAndAMessageLeftUnfinishedAreCountedNotHandedOn)
{
  Got got;
  UdpmAssembler asm_(got.handler());
  std::vector<std::vector<std::uint8_t>> bad = {
    {},                                                      // empty
    { 0x4c, 0x43, 0x30 },                                   // shorter than a header
    { 'J', 'U', 'N', 'K', 0, 0, 0, 1, 'c', 0, 'x' },        // another magic
    shortPacket(1, "", "no channel"),                        // an empty channel name
  };
  auto unterminated = be32(0x4c433032);
  append(&unterminated, be32(2));
  for (char c : std::string("CHANNEL_WITHOUT_ITS_END"))
    unterminated.push_back(static_cast<std::uint8_t>(c));
  bad.push_back(unterminated);
  bad.push_back(fragment(3, 4, 3, 1, 2, "", "too long"));   // past the message's end
  bad.push_back(fragment(3, 4, 0, 2, 2, "C", "ab"));        // fragment number beyond the count
  bad.push_back(fragment(3, 4, 0, 0, 0, "C", "ab"));        // no fragments at all
  bad.push_back(fragment(3, 0xffffffffu, 0, 0, 2, "C", "ab"));  // a size no message may have
  for (const auto& p : bad)
    asm_.add(p.data(), p.size(), 4);
  EXPECT_EQ(got.size(), 0u);
  EXPECT_EQ(asm_.counts().malformed, bad.size());
  // a fragment lost: the sender's next message replaces the unfinished one, which is counted
  const auto a0 = fragment(10, 4, 0, 0, 2, "C", "ab");
  asm_.add(a0.data(), a0.size(), 4);
  const auto b = shortPacket(11, "C", "next");
  asm_.add(b.data(), b.size(), 4);  // a short message does not end the partial one
  const auto c0 = fragment(12, 4, 0, 0, 2, "C", "wx"), c1 = fragment(12, 4, 2, 1, 2, "", "yz");
  asm_.add(c0.data(), c0.size(), 4);
  asm_.add(c1.data(), c1.size(), 4);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got.messages[0].second, "next");
  EXPECT_EQ(got.messages[1].second, "wxyz");
  EXPECT_EQ(asm_.counts().incomplete, 1u);
}

// liblcm publishes; the reader and a liblcm subscriber on the same group and port both get every
// message, short and fragmented (120 kB, two fragments; liblcm's own receive buffer is 200 kB);
// garbage sent to the group is counted, and the next message still comes. (liblcm also sends a
// message of its own at start, on LCM_SELF_TEST: left out here.)
TEST(UdpmReader, ReadsWhatLiblcmPublishesOverRealMulticastBesideALiblcmSubscriber)
{
  const std::string url = "udpm://239.255.76.67:" + std::to_string(testPort()) + "?ttl=0";
  UdpmAddress a;
  std::string why;
  ASSERT_TRUE(parseUdpmUrl(url, &a, &why)) << why;
  Got got;
  const auto keep = got.handler();
  UdpmReader reader(a, [&](const std::string& channel, const std::uint8_t* d, std::size_t n) {
    if (channel != "LCM_SELF_TEST")
      keep(channel, d, n);
  });
  ASSERT_TRUE(reader.ok()) << reader.why();
  lcm_t* lcm = lcm_create(url.c_str());
  ASSERT_NE(lcm, nullptr);
  int theirs = 0;
  lcm_subscription_t* sub = lcm_subscribe(
      lcm, "BIG|SMALL", [](const lcm_recv_buf_t*, const char*, void* n) { ++*static_cast<int*>(n); }, &theirs);
  ASSERT_NE(sub, nullptr);
  std::atomic<bool> run{ true };
  std::thread handler([&] {
    while (run)
      lcm_handle_timeout(lcm, 20);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::string big(120000, '\0');
  for (std::size_t i = 0; i < big.size(); ++i)
    big[i] = static_cast<char>(i * 7 + 3);
  ASSERT_EQ(lcm_publish(lcm, "SMALL", "one", 3), 0);
  ASSERT_EQ(lcm_publish(lcm, "BIG", big.data(), static_cast<unsigned>(big.size())), 0);
  // garbage to the group, from a socket of our own
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(a.port));
  inet_pton(AF_INET, a.group.c_str(), &to.sin_addr);
  const unsigned char zero = 0;
  setsockopt(s, IPPROTO_IP, IP_MULTICAST_TTL, &zero, 1);
  const char junk[] = "not an LCM packet";
  ASSERT_GT(::sendto(s, junk, sizeof junk, 0, reinterpret_cast<sockaddr*>(&to), sizeof to), 0);
  ::close(s);
  ASSERT_EQ(lcm_publish(lcm, "SMALL", "two", 3), 0);
  for (int k = 0; k < 200 && (got.size() < 3 || theirs < 3); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  run = false;
  handler.join();
  lcm_unsubscribe(lcm, sub);
  lcm_destroy(lcm);
  reader.stop();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got.messages[0], std::make_pair(std::string("SMALL"), std::string("one")));
  EXPECT_EQ(got.messages[1].first, "BIG");
  EXPECT_TRUE(got.messages[1].second == big) << "the 120 kB message, reassembled";
  EXPECT_EQ(got.messages[2], std::make_pair(std::string("SMALL"), std::string("two")));
  EXPECT_EQ(theirs, 3) << "liblcm's subscriber on the same port got them too";
  EXPECT_EQ(reader.counts().malformed, 1u);
}

TEST(UdpmReader, AGroupThatCannotBeJoinedSaysWhy)
{
  UdpmAddress a;
  a.group = "10.1.2.3";  // not multicast: parseUdpmUrl refuses it, and so does the kernel
  Got got;
  UdpmReader reader(a, got.handler());
  EXPECT_FALSE(reader.ok());
  EXPECT_NE(reader.why().find("10.1.2.3"), std::string::npos) << reader.why();
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
