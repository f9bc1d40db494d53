// The start gate's core (start_gate.h): parsing ~wait_for and telling who is not up yet.
#include <gtest/gtest.h>

#include "workcell_sim/start_gate.h"

using workcell_sim::Awaited;

TEST(StartGate, ParsesNodeTopicEntriesSeparatedByWhitespace)
{
  const auto a = workcell_sim::parseAwaited("  /csr:/tlrps/control\n /tlrps:/arm/status ");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], (Awaited{ "/csr", "/tlrps/control" }));
  EXPECT_EQ(a[1], (Awaited{ "/tlrps", "/arm/status" }));
  EXPECT_TRUE(workcell_sim::parseAwaited("").empty());
}

TEST(StartGate, ABadEntryIsNamed)
{
  for (const char* bad : { "/csr", "csr:/tlrps/control", "/csr:tlrps/control", "/csr:", ":/x", "/a:/b:/c" })
  {
    try
    {
      workcell_sim::parseAwaited(std::string("/tlrps:/arm/status ") + bad);
      ADD_FAILURE() << bad << " accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(StartGate, ANodeIsUpOnlyOnceItSubscribesItsTopic)
{
  const auto awaited = workcell_sim::parseAwaited("/csr:/tlrps/control /tlrps:/arm/status");
  // /csr is registered and subscribes other topics, but not yet the one it subscribes last
  std::map<std::string, std::set<std::string>> subs{ { "/tlrps/update", { "/csr" } }, { "/arm/status", { "/tlrps" } } };
  auto left = workcell_sim::notUp(awaited, subs);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].node, "/csr");
  EXPECT_EQ(workcell_sim::describe(left), "/csr (no /tlrps/control yet)");
  subs["/tlrps/control"].insert("/other");
  EXPECT_EQ(workcell_sim::notUp(awaited, subs).size(), 1u);   // someone else's subscription is not /csr's
  subs["/tlrps/control"].insert("/csr");
  EXPECT_TRUE(workcell_sim::notUp(awaited, subs).empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
