"""The rostests' helper (tlrps_control's and workcell_sim's): the latest message on a topic, and
waiting for one that satisfies a predicate (topics are not ordered against each other: a test waits
for the state it needs)."""
import time

import rospy


class Latest(object):
    def __init__(self, topic, cls):
        self.msg = None
        self.sub = rospy.Subscriber(topic, cls, self.put)

    def put(self, msg):
        self.msg = msg

    def wait(self, predicate, timeout=20.0, what=''):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.msg is not None and predicate(self.msg):
                return self.msg
            time.sleep(0.02)
        raise AssertionError('timed out waiting for %s' % what)
