// arm_sim's start gate (no ROS): the plant holds its clock at t = 0 until every node it waits for is up,
// each shown up by a subscription it makes once its own setup is done ("/csr:/tlrps/control": CSR
// subscribes /tlrps/control last). Like a simulator started paused and unpaused when the system is
// ready. A fixed hold in wall seconds is not enough: two runs starting at once on 2 cores brought their
// Python nodes up 7 s after launch, and at 140 x the plant had run 300 s by then, with its failures
// and no CSR to answer them (README, The start gate).
#pragma once

#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace workcell_sim
{
/** @brief One node the plant waits for, and the topic whose subscription shows it is up. */
struct Awaited
{
  std::string node;
  std::string topic;
  bool operator==(const Awaited& o) const
  {
    return node == o.node && topic == o.topic;
  }
};

/** @brief "NODE:TOPIC NODE:TOPIC ..." (whitespace between entries; names global, starting with '/').
 *  Throws std::invalid_argument naming the first entry that is not of that form. */
inline std::vector<Awaited> parseAwaited(const std::string& spec)
{
  std::vector<Awaited> out;
  std::istringstream in(spec);
  std::string entry;
  while (in >> entry)
  {
    const auto colon = entry.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == entry.size() || entry[0] != '/' ||
        entry[colon + 1] != '/' || entry.find(':', colon + 1) != std::string::npos)
      throw std::invalid_argument("wait_for entry '" + entry +
                                  "' is not NODE:TOPIC with both names global (e.g. /csr:/tlrps/control)");
    out.push_back({ entry.substr(0, colon), entry.substr(colon + 1) });
  }
  return out;
}

/** @brief Those of `awaited` not yet up, given each topic's subscribing nodes (the master's state). */
inline std::vector<Awaited> notUp(const std::vector<Awaited>& awaited,
                                  const std::map<std::string, std::set<std::string>>& subscribers)
{
  std::vector<Awaited> out;
  for (const auto& a : awaited)
  {
    const auto it = subscribers.find(a.topic);
    if (it == subscribers.end() || !it->second.count(a.node))
      out.push_back(a);
  }
  return out;
}

/** @brief "/csr (no /tlrps/control yet), ..." for a log line. */
inline std::string describe(const std::vector<Awaited>& awaited)
{
  std::string s;
  for (const auto& a : awaited)
    s += (s.empty() ? "" : ", ") + a.node + " (no " + a.topic + " yet)";
  return s;
}
}  // namespace workcell_sim
