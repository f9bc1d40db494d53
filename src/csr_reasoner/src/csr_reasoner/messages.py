"""The interface language as plain Python values, so that the core needs no rospy.

The numeric constants are those of workcell_msgs (ObjectChange, TaskCommand, TaskReport).
"""
import math

ADD, MOVE, DELETE, FAIL = 0, 1, 2, 3
CHANGE_NAMES = {ADD: 'Add', MOVE: 'Move', DELETE: 'Delete', FAIL: 'Fail'}
PUT_IN, PUT_AT, PUT_DOWN = 0, 1, 2
VERB_NAMES = {PUT_IN: 'put-in', PUT_AT: 'put-at', PUT_DOWN: 'put-down'}
DONE, FAILED_GRASP, COLLISION, UNREACHABLE_OBJECT, UNREACHABLE_LOCATION, REJECTED = range(6)
OUTCOME_NAMES = {DONE: 'DONE', FAILED_GRASP: 'FAILED_GRASP', COLLISION: 'COLLISION',
                 UNREACHABLE_OBJECT: 'UNREACHABLE_OBJECT', UNREACHABLE_LOCATION: 'UNREACHABLE_LOCATION',
                 REJECTED: 'REJECTED'}
# REJECTED only, why (TaskReport.REJECTED_*): the last three are passing causes, to retry
REJECTED_WRONG, REJECTED_BUSY, REJECTED_NOT_IN_CONTROL, REJECTED_NOT_READY = range(4)
TRANSIENT_REJECTIONS = (REJECTED_BUSY, REJECTED_NOT_IN_CONTROL, REJECTED_NOT_READY)


class Change(object):
    """One line of an update bracket: Add, Move, Delete (paper 2.2.2) or Fail (extension)."""

    def __init__(self, kind, obj, type_name='', x=0.0, y=0.0, theta=0.0):
        self.kind = kind
        self.object = obj
        self.type = type_name
        self.x = x
        self.y = y
        self.theta = theta

    def finite(self):
        return all(math.isfinite(v) for v in (self.x, self.y, self.theta))

    def __repr__(self):
        return '%s %s %s (%.3f %.3f %.1f)' % (CHANGE_NAMES.get(self.kind, '?'), self.object, self.type, self.x,
                                             self.y, self.theta)


class Update(object):
    """Begin-update ... End-update: the changes in order, the snapshot time and whether it is full."""

    def __init__(self, stamp, changes, full=False, seq=0):
        self.stamp = stamp
        self.changes = list(changes)
        self.full = full
        self.seq = seq


class Report(object):
    """TLRPS's answer to one command."""

    def __init__(self, command_id, outcome, obj='', object_in_path='', x=0.0, y=0.0, detail='', stamp=None,
                 rejection=REJECTED_WRONG, held=''):
        self.stamp = stamp
        self.rejection = rejection   # REJECTED only: why
        self.held = held             # what TLRPS's hand holds now ("" for nothing)
        self.command_id = command_id
        self.outcome = outcome
        self.object = obj
        self.object_in_path = object_in_path
        self.x = x
        self.y = y
        self.detail = detail


class Command(object):
    """A task-level command for TLRPS (source csr)."""

    def __init__(self, cid, verb, obj, compartment='', x=0.0, y=0.0):
        self.id = cid
        self.verb = verb
        self.object = obj
        self.compartment = compartment
        self.x = x
        self.y = y

    def __repr__(self):
        if self.verb == PUT_IN:
            return 'put-in %s %s' % (self.object, self.compartment)
        return '%s %s %.3f %.3f' % (VERB_NAMES[self.verb], self.object, self.x, self.y)
