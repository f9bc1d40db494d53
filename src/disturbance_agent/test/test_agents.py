"""The external agents (no ROS): scripted events at their times, seeded random events, spares, adversarial."""
import os
import unittest

from workcell_description import config

from disturbance_agent.agents import ExternalAgent, WorldObject

SCENARIO = config.load_scenario(os.path.join(config.package_config_dir(), 'scenarios', 'default.yaml'))


def default_scenario(spare_rate=0.0, events=True, random_events=False):
    """The default scenario, fresh from its file: its scripted events or none, its random events or
    none, and this spare rate."""
    sc = config.load_scenario(os.path.join(config.package_config_dir(), 'scenarios', 'default.yaml'))
    if not events:
        sc.events = []
    if not random_events:
        sc.random_rates = dict((k, 0.0) for k in sc.random_rates)
    sc.spare_rate = spare_rate
    return sc


def world_of(scenario):
    return [WorldObject(o.id, o.type, o.x, o.y, o.compartment or '') for o in scenario.initial_objects]


class TestExternalAgent(unittest.TestCase):

    def test_scripted_events_come_at_their_times(self):
        sc = default_scenario(spare_rate=0.0)
        agent = ExternalAgent(sc)
        world = world_of(sc)
        self.assertEqual(agent.due(100.0, world), [])          # the start: t = 0 at ROS time 100
        self.assertEqual(agent.due(399.0, world), [])
        acts = agent.due(400.0, world)
        self.assertEqual([(a.source, a.kind, a.object) for a in acts], [('scripted', 'break', 'box-2')])
        acts = agent.due(2000.0, world)
        self.assertEqual([a.kind for a in acts], ['move', 'spawn', 'remove'])
        self.assertEqual(acts[1].type, 'cylinder')

    def test_start_delay_postpones_the_scenario(self):
        sc = default_scenario(spare_rate=0.0)
        agent = ExternalAgent(sc, start_delay=50.0)
        world = world_of(sc)
        self.assertEqual(agent.due(0.0, world), [])
        self.assertEqual(agent.due(349.0, world), [])          # the first event is at t = 300 s
        self.assertEqual([a.object for a in agent.due(350.0, world)], ['box-2'])

    def test_start_time_anchors_the_scenario_and_catches_up(self):
        sc = default_scenario(spare_rate=0.0)
        agent = ExternalAgent(sc, start_time=0.0)
        # the agent first looks at t = 650 s of plant time: the events of 300 and 600 s are due at once
        self.assertEqual([a.object for a in agent.due(650.0, world_of(sc))], ['box-2', 'box-4'])

    def test_random_events_are_seeded_and_follow_their_rates(self):
        sc = default_scenario(spare_rate=0.0, events=False, random_events=True)
        sc.random_rates = {'add': 0.0, 'move': 0.05, 'remove': 0.0, 'break': 0.02}
        runs = []
        for _ in range(2):
            agent = ExternalAgent(sc, seed=5)
            world = world_of(sc)
            acts = []
            for t in range(0, 2001):
                acts += agent.due(float(t), world)
            runs.append([repr(a) for a in acts])
        self.assertEqual(runs[0], runs[1])
        moves = sum(1 for a in runs[0] if ' move ' in a)
        breaks = sum(1 for a in runs[0] if ' break ' in a)
        self.assertTrue(60 <= moves <= 140, moves)     # 100 expected over 2000 s
        self.assertTrue(20 <= breaks <= 60, breaks)    # 40 expected
        other = ExternalAgent(sc, seed=6)
        self.assertNotEqual([repr(a) for t in range(0, 200) for a in other.due(float(t), world_of(sc))],
                            runs[0][:len(runs[0])])

    def test_random_events_do_not_depend_on_how_often_the_agent_is_called(self):
        sc = default_scenario(spare_rate=0.0, events=False, random_events=True)
        sc.random_rates = {'add': 0.01, 'move': 0.02, 'remove': 0.0, 'break': 0.0}
        fine, coarse = ExternalAgent(sc, seed=9, start_time=0.0), ExternalAgent(sc, seed=9, start_time=0.0)
        world = world_of(sc)
        a = [repr(x) for t in range(0, 1001) for x in fine.due(float(t), world)]
        b = [repr(x) for t in range(0, 1001, 50) for x in coarse.due(float(t), world)]
        self.assertEqual(sorted(a), sorted(b))
        self.assertGreater(len(a), 10)

    def test_breaks_only_hit_operating_installed_components(self):
        sc = default_scenario(spare_rate=0.0, events=False, random_events=True)
        sc.random_rates = {'add': 0.0, 'move': 0.0, 'remove': 0.0, 'break': 1.0}
        agent = ExternalAgent(sc, seed=1)
        world = world_of(sc)
        installed = set(o.id for o in world if o.compartment)
        for t in range(50):
            for a in agent.due(float(t), world):
                self.assertIn(a.object, installed)

    def test_spares_arrive_in_the_area_until_it_is_full(self):
        sc = default_scenario(spare_rate=0.1, events=False)
        agent = ExternalAgent(sc, seed=2)
        world = world_of(sc)
        spawned = []
        refused = []
        for t in range(0, 600):
            for a in agent.due(float(t), world):
                self.assertEqual((a.source, a.kind), ('spares', 'spawn'))
                if a.refused:
                    refused.append(a)
                    continue
                self.assertTrue(sc.workcell.areas['staging'].contains(a.x, a.y))
                world.append(WorldObject('%s-x%d' % (a.type, len(spawned)), a.type, a.x, a.y))
                spawned.append(a)
        in_area = [o for o in world if sc.workcell.areas['staging'].contains(o.x, o.y)]
        self.assertLessEqual(len(in_area), sc.max_spares)
        self.assertGreater(len(spawned), 0)
        # once full, a spare that comes is an event that says so, and nothing is put anywhere
        self.assertGreater(len(refused), 0)
        self.assertTrue(all(a.refused.startswith('no room: the staging area holds') for a in refused), refused[0].refused)

    def test_every_policy_of_a_seed_has_the_same_arrivals_whatever_the_area_holds(self):
        # the bounds take each run's arrivals: a policy that let the staging area fill must not have
        # fewer of them than one that kept it empty (session 19: busy's "bound" was 0.65 that way, and
        # its runs reached 0.75 once the scrap area no longer held the arm up)
        sc = default_scenario(spare_rate=0.1, events=False)
        def arrivals(keep_empty):
            agent = ExternalAgent(sc, seed=4)
            world = world_of(sc)
            out = []
            for t in range(0, 600):
                for a in agent.due(float(t), world):
                    out.append((a.t, a.type))
                    if not a.refused and not keep_empty:
                        world.append(WorldObject('%s-x%d' % (a.type, len(out)), a.type, a.x, a.y))
            return out
        full, empty = arrivals(False), arrivals(True)
        self.assertEqual(full, empty)
        self.assertGreater(len(full), 30)

    def test_the_scrap_area_is_emptied_every_collect_scrap_seconds(self):
        sc = default_scenario(spare_rate=0.0, events=False)
        sc.collect_scrap = 300.0
        scrap = sc.workcell.areas['scrap']
        agent = ExternalAgent(sc)
        world = world_of(sc) + [WorldObject('box-9', 'box', scrap.x, scrap.y, failed=False),
                                WorldObject('box-10', 'box', scrap.x + 0.03, scrap.y, held=True)]
        self.assertEqual(agent.due(0.0, world), [])
        self.assertEqual(agent.due(299.0, world), [])
        acts = agent.due(300.0, world)
        # what lies in the scrap goes, not what the arm holds there, nor anything elsewhere
        self.assertEqual([(a.source, a.kind, a.object) for a in acts], [('spares', 'remove', 'box-9')])
        self.assertEqual(agent.due(301.0, world), [])
        self.assertEqual(len(agent.due(600.0, world)), 1)
        sc.collect_scrap = 0.0
        never = ExternalAgent(sc)
        self.assertEqual(never.due(0.0, world) + never.due(10000.0, world), [])

    def test_a_spot_just_given_out_is_not_given_again_before_the_world_shows_it(self):
        # far faster than real time the world seen lags: two spares one plant second apart went to one
        # spot, the second on top of the first
        sc = default_scenario(spare_rate=10.0, events=False)
        agent = ExternalAgent(sc, seed=2)
        world = world_of(sc)                   # never updated: the snapshot is stale
        spots = []
        for t in (0.0, 1.0, 2.0, 3.0):
            spots += [(a.x, a.y) for a in agent.due(t, world) if a.kind == 'spawn' and not a.refused]
        self.assertGreater(len(spots), 1)
        self.assertEqual(len(spots), len(set(spots)), spots)
        in_area = [o for o in world if sc.workcell.areas['staging'].contains(o.x, o.y)]
        self.assertLessEqual(len(in_area) + len(spots), sc.max_spares)

    def test_adversarial_moves_the_object_the_arm_is_after(self):
        sc = default_scenario(spare_rate=0.0, events=False)
        sc.adversarial = True
        agent = ExternalAgent(sc, seed=3, adversarial_delay=2.0)
        world = world_of(sc)
        agent.due(0.0, world)
        agent.on_command('cylinder-3', 10.0)
        self.assertEqual(agent.due(11.0, world), [])
        acts = agent.due(12.0, world)
        self.assertEqual([(a.source, a.kind, a.object) for a in acts], [('adversarial', 'move', 'cylinder-3')])


if __name__ == '__main__':
    unittest.main()
