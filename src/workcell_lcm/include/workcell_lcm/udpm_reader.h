// UdpmReader: receives LCM's UDP multicast (udpm) messages with one thread that waits on the socket
// itself and calls the handler. liblcm 1.3's udpm provider receives in a thread of its own and hands
// each message to the application's thread through a pipe: two thread wake-ups a message where this
// has one. Measured here (session 22, 2-core VM, one-way on loopback, p50): a socket read by one
// blocking thread 31 to 43 us, the same packets through liblcm's udpm 82 to 106 us.
//
// The packets are LCM's own (the LCM UDP multicast protocol: "LC02" a message in one datagram, "LC03"
// one fragment of a larger one, reassembled here), sent by liblcm's lcm_publish; the socket is bound
// with SO_REUSEADDR as liblcm binds its own, so lcm-spy, lcm-logger or any other LCM reader on the
// machine gets the same packets. Only udpm:// URLs (parseUdpmUrl); for another provider use liblcm.
// No ROS, no liblcm: a header of its own, POSIX sockets and std::thread.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace workcell_lcm
{
/** @brief Where an LCM udpm URL says to listen. */
struct UdpmAddress
{
  std::string group = "239.255.76.67";  // LCM's default multicast group and port
  int port = 7667;
  int recv_buf_size = 0;                // SO_RCVBUF asked for (0: the kernel's default)
};

/** @brief Parse an LCM URL for udpm: "udpm://GROUP:PORT?opt=value&..." (ttl, which only a sender
 *  uses, and recv_buf_size are known). "" means $LCM_DEFAULT_URL, or LCM's default. False, with the
 *  reason, for another provider, a group that is no IPv4 multicast address, a bad port or option. */
inline bool parseUdpmUrl(const std::string& url_in, UdpmAddress* out, std::string* why)
{
  std::string url = url_in;
  if (url.empty())
  {
    const char* env = std::getenv("LCM_DEFAULT_URL");
    url = env && *env ? env : "udpm://239.255.76.67:7667?ttl=0";
  }
  const std::string scheme = "udpm://";
  if (url.compare(0, scheme.size(), scheme) != 0)
  {
    *why = "'" + url + "' is not an LCM udpm:// URL";
    return false;
  }
  UdpmAddress a;
  std::string rest = url.substr(scheme.size()), query;
  const std::size_t q = rest.find('?');
  if (q != std::string::npos)
  {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  const std::size_t colon = rest.find(':');
  if (!rest.empty())
    a.group = rest.substr(0, colon);
  if (colon != std::string::npos)
  {
    const std::string p = rest.substr(colon + 1);
    char* end = nullptr;
    const long v = std::strtol(p.c_str(), &end, 10);
    if (p.empty() || *end != '\0' || v <= 0 || v > 65535)
    {
      *why = "'" + url + "': the port '" + p + "' is not one of 1 to 65535";
      return false;
    }
    a.port = static_cast<int>(v);
  }
  in_addr addr{};
  if (inet_pton(AF_INET, a.group.c_str(), &addr) != 1 || !IN_MULTICAST(ntohl(addr.s_addr)))
  {
    *why = "'" + url + "': '" + a.group + "' is not an IPv4 multicast address";
    return false;
  }
  std::size_t from = 0;
  while (from < query.size())
  {
    std::size_t amp = query.find('&', from);
    if (amp == std::string::npos)
      amp = query.size();
    const std::string kv = query.substr(from, amp - from);
    from = amp + 1;
    if (kv.empty())
      continue;
    const std::size_t eq = kv.find('=');
    const std::string k = kv.substr(0, eq), v = eq == std::string::npos ? "" : kv.substr(eq + 1);
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (k == "ttl")
      continue;  // the sender's
    if (k == "recv_buf_size" && !v.empty() && *end == '\0' && n >= 0 && n <= (1L << 30))
    {
      a.recv_buf_size = static_cast<int>(n);
      continue;
    }
    *why = "'" + url + "': option '" + kv + "' is not ttl=N or recv_buf_size=BYTES";
    return false;
  }
  *out = a;
  return true;
}

/** @brief LCM's udpm packets to whole messages: a message in one datagram ("LC02") at once, a
 *  fragmented one ("LC03") once every fragment of it has come from its sender. No sockets. */
class UdpmAssembler
{
public:
  using Handler = std::function<void(const std::string& channel, const std::uint8_t* data, std::size_t size)>;

  /** @brief Counts since start, for the logs. */
  struct Counts
  {
    std::uint64_t packets = 0;    // datagrams read
    std::uint64_t messages = 0;   // whole messages handed to the handler
    std::uint64_t malformed = 0;  // datagrams that are no LCM packet (bad magic, truncated, a channel
                                  // without its end, a fragment that does not fit its message)
    std::uint64_t incomplete = 0; // fragmented messages given up (a later one of their sender came first)
  };

  explicit UdpmAssembler(Handler handler) : handler_(std::move(handler))
  {
  }

  /** @brief One datagram from `sender` (any key that tells senders apart: address and port). */
  void add(const std::uint8_t* p, std::size_t n, std::uint64_t sender)
  {
    ++packets_;
    if (n < 8)
      return bad();
    const std::uint32_t magic = be32(p), seqno = be32(p + 4);
    if (magic == kShort)
    {
      const auto* end = static_cast<const std::uint8_t*>(std::memchr(p + 8, 0, n - 8));
      if (!end || end == p + 8)
        return bad();
      const std::string channel(reinterpret_cast<const char*>(p + 8), static_cast<std::size_t>(end - (p + 8)));
      ++messages_;
      handler_(channel, end + 1, static_cast<std::size_t>((p + n) - (end + 1)));
      return;
    }
    if (magic != kLong || n < 20)
      return bad();
    const std::uint32_t size = be32(p + 8), offset = be32(p + 12);
    const std::uint16_t no = be16(p + 16), count = be16(p + 18);
    const std::uint8_t* data = p + 20;
    std::size_t len = n - 20;
    if (count == 0 || no >= count || size > kMaxMessage)
      return bad();
    std::string channel;
    if (no == 0)
    {
      // the first fragment carries the channel before its data
      const auto* end = static_cast<const std::uint8_t*>(std::memchr(data, 0, len));
      if (!end || end == data)
        return bad();
      channel.assign(reinterpret_cast<const char*>(data), static_cast<std::size_t>(end - data));
      len -= static_cast<std::size_t>(end + 1 - data);
      data = end + 1;
    }
    if (offset > size || len > size - offset)
      return bad();
    auto it = partial_.find(sender);
    if (it != partial_.end() && (it->second.seqno != seqno || it->second.size != size || it->second.count != count))
    {
      // the sender went on to another message: the one it left unfinished lost a fragment
      ++incomplete_;
      pending_ -= it->second.data.size();
      partial_.erase(it);
      it = partial_.end();
    }
    if (it == partial_.end())
    {
      if (pending_ + size > kMaxPending)
      {
        // too much unfinished at once (many senders of large messages, or garbage): start afresh
        incomplete_ += partial_.size();
        partial_.clear();
        pending_ = 0;
      }
      Partial fresh;
      fresh.seqno = seqno;
      fresh.size = size;
      fresh.count = count;
      fresh.left = count;
      fresh.data.assign(size, 0);
      fresh.seen.assign(count, false);
      pending_ += size;
      it = partial_.emplace(sender, std::move(fresh)).first;
    }
    Partial& m = it->second;
    if (no == 0)
      m.channel = channel;
    if (!m.seen[no])
    {
      std::memcpy(m.data.data() + offset, data, len);
      m.seen[no] = true;
      --m.left;
    }
    if (m.left == 0 && !m.channel.empty())
    {
      const Partial done = std::move(m);
      pending_ -= done.data.size();
      partial_.erase(it);
      ++messages_;
      handler_(done.channel, done.data.data(), done.data.size());
    }
  }

  Counts counts() const
  {
    Counts c;
    c.packets = packets_;
    c.messages = messages_;
    c.malformed = malformed_;
    c.incomplete = incomplete_;
    return c;
  }

private:
  static constexpr std::uint32_t kShort = 0x4c433032;  // "LC02"
  static constexpr std::uint32_t kLong = 0x4c433033;   // "LC03"
  static constexpr std::uint32_t kMaxMessage = 64u << 20;
  static constexpr std::size_t kMaxPending = 64u << 20;

  struct Partial
  {
    std::uint32_t seqno = 0, size = 0;
    std::uint16_t count = 0;
    int left = 0;  // fragments still to come
    std::string channel;
    std::vector<std::uint8_t> data;
    std::vector<bool> seen;
  };

  static std::uint32_t be32(const std::uint8_t* p)
  {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
  }
  static std::uint16_t be16(const std::uint8_t* p)
  {
    return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
  }
  void bad()
  {
    ++malformed_;
  }

  Handler handler_;
  std::map<std::uint64_t, Partial> partial_;  // unfinished fragmented messages, by sender
  std::size_t pending_ = 0;
  std::atomic<std::uint64_t> packets_{ 0 }, messages_{ 0 }, malformed_{ 0 }, incomplete_{ 0 };
};

/** @brief One thread reading LCM udpm packets from a multicast group and calling the handler with
 *  each whole message (channel, bytes), in the reader's thread. */
class UdpmReader
{
public:
  using Handler = UdpmAssembler::Handler;
  using Counts = UdpmAssembler::Counts;

  /** @brief Join the group and start reading; ok() says whether it could (why() says why not). */
  UdpmReader(const UdpmAddress& address, Handler handler) : assembler_(std::move(handler))
  {
    if (!open(address))
    {
      close();
      return;
    }
    thread_ = std::thread([this] { loop(); });
  }
  ~UdpmReader()
  {
    stop();
  }
  UdpmReader(const UdpmReader&) = delete;
  UdpmReader& operator=(const UdpmReader&) = delete;

  bool ok() const
  {
    return fd_ >= 0;
  }
  const std::string& why() const
  {
    return why_;
  }
  Counts counts() const
  {
    return assembler_.counts();
  }

  /** @brief Stop the thread and leave the group (the destructor does). */
  void stop()
  {
    if (thread_.joinable())
    {
      const char c = 0;
      while (::write(wake_[1], &c, 1) < 0 && errno == EINTR)
      {
      }
      thread_.join();
    }
    close();
  }

private:
  bool fail(const std::string& what)
  {
    why_ = what + ": " + std::strerror(errno);
    return false;
  }

  bool open(const UdpmAddress& a)
  {
    if (::pipe(wake_) != 0)
      return fail("a pipe to stop the reader");
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0)
      return fail("a UDP socket");
    const int one = 1;
    if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0)
      return fail("SO_REUSEADDR");
    if (a.recv_buf_size > 0 && ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &a.recv_buf_size, sizeof a.recv_buf_size) != 0)
      return fail("SO_RCVBUF");
    sockaddr_in bind_to{};
    bind_to.sin_family = AF_INET;
    bind_to.sin_addr.s_addr = htonl(INADDR_ANY);
    bind_to.sin_port = htons(static_cast<std::uint16_t>(a.port));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&bind_to), sizeof bind_to) != 0)
      return fail("binding port " + std::to_string(a.port));
    ip_mreq join{};
    if (inet_pton(AF_INET, a.group.c_str(), &join.imr_multiaddr) != 1)
    {
      errno = EINVAL;
      return fail("the group " + a.group);
    }
    join.imr_interface.s_addr = htonl(INADDR_ANY);
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) != 0)
      return fail("joining " + a.group + " (is there a multicast route? LCM's multicast_setup)");
    return true;
  }

  void close()
  {
    if (fd_ >= 0)
      ::close(fd_);
    for (int& w : wake_)
      if (w >= 0)
      {
        ::close(w);
        w = -1;
      }
    fd_ = -1;
  }

  void loop()
  {
    std::vector<std::uint8_t> buf(65536);
    pollfd fds[2] = { { fd_, POLLIN, 0 }, { wake_[0], POLLIN, 0 } };
    for (;;)
    {
      const int r = ::poll(fds, 2, -1);
      if (r < 0 && errno == EINTR)
        continue;
      if (r < 0 || (fds[1].revents & POLLIN))
        return;
      if (!(fds[0].revents & POLLIN))
        continue;
      sockaddr_in from{};
      socklen_t from_len = sizeof from;
      const ssize_t n = ::recvfrom(fd_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &from_len);
      if (n < 0)
        continue;  // EINTR, or an ICMP error queued on the socket: the next packet
      const std::uint64_t sender = (std::uint64_t(ntohl(from.sin_addr.s_addr)) << 16) | ntohs(from.sin_port);
      assembler_.add(buf.data(), static_cast<std::size_t>(n), sender);
    }
  }

  UdpmAssembler assembler_;
  int fd_ = -1;
  int wake_[2] = { -1, -1 };
  std::string why_;
  std::thread thread_;
};
}  // namespace workcell_lcm
