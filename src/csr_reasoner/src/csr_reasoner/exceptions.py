"""TLRPS's exceptions (paper, section 2.2.2): how CSR takes a report that ends the command in
flight. DONE completes the primitive task; FAILED_GRASP retries once an update mentions the object;
COLLISION moves a blocking component out of the way (or retries later; a part lying where the
command was to put its own goes to another place instead); UNREACHABLE_OBJECT and
UNREACHABLE_LOCATION stop offering the object or the spot; REJECTED drops the task. No ROS here.

TlrpsExceptions is one part of the Reasoner (reasoner.py), which holds the state it works on.
"""
import math

from csr_reasoner import agenda as ag
from csr_reasoner import messages as m
from csr_reasoner.objects import FAILED, HELD, NEW, REMOVED, TABLE, UNREACHABLE


class TlrpsExceptions(object):
    """Report processing: the outcome of each command CSR issued."""

    def process_report(self, report):
        """How the command in flight ended: done, or one of the paper's exceptions."""
        self.revision += 1
        if report.stamp is not None:
            self.now = max(self.now, report.stamp)
        self._heard_from_tlrps()
        task = self.commands.get(report.command_id)
        if task is not None and report.object and report.object != task.component:
            # another sender's command with the same id (its report names its own object)
            self.error('report of command %d names %s, but CSR\'s command %d moves %s: not its report; ignored' % (
                report.command_id, report.object, report.command_id, task.component))
            return
        task = self.commands.pop(report.command_id, None)
        if task is not None and report.outcome == m.REJECTED and report.rejection == m.REJECTED_BUSY:
            first = [k for k, v in self.superseded.items() if v == report.command_id]
            if first and self.commands.get(first[0]) is task:
                # the reissue was refused because TLRPS is still at the first command: wait for that one
                del self.superseded[first[0]]
                task.command_id = first[0]
                self.active, self.issued_at, self.silent, self.reissue = task, self.now, False, False
                self.info('TLRPS is still at command %d (%r): its report is awaited' % (first[0], task))
                return
        # a report of a command that was reissued, or of its reissue: the other is no longer awaited
        for a, b in list(self.superseded.items()):
            if report.command_id in (a, b):
                del self.superseded[a]
                self.commands.pop(b if report.command_id == a else a, None)
                self._ignore_late.add(b if report.command_id == a else a)
        if task is None and report.command_id in self._ignore_late:
            self._ignore_late.discard(report.command_id)
            self.info('late report of command %d, superseded; ignored' % report.command_id)
            return
        if task is None:
            self.error('report for unknown command %d (%s, %s); ignored' % (
                report.command_id, m.OUTCOME_NAMES.get(report.outcome, report.outcome), report.object))
            return
        if report.outcome not in m.OUTCOME_NAMES:
            self.error('report for command %d has unknown outcome %r; treated as REJECTED' % (report.command_id,
                                                                                          report.outcome))
            report.outcome = m.REJECTED
        self.active = None
        self.issued_at = None
        self.silent = False
        self.reissue = False   # TLRPS answered the command itself
        self.in_hand = report.held if report.held in self.components else ''
        if report.held and not self.in_hand:
            self.error('report %d: the hand holds %s, which CSR does not know' % (report.command_id, report.held))
        comp = self.components.get(task.component)
        if comp is not None and comp.status == HELD:
            comp.status = comp.before_held
        name = m.OUTCOME_NAMES[report.outcome]
        gone = comp is None or not comp.present
        orphan = (task.kind == ag.MOVE_COMPONENT and task.supertask and self.agenda.get(task.supertask) is None
                  and not task.after)
        if report.outcome != m.DONE and (gone or orphan):
            # nothing to retry: the component left the domain, or the task this move cleared the way for
            self._drop(task, '%s, and %s' % (name, 'its component is gone' if gone else 'its supertask is gone'))
            return
        if report.outcome == m.COLLISION:
            # moving a blocker out of the way that collides in turn counts too (at 300 x: 146 in a row)
            self.collisions_in_a_row += 1
            if self.collisions_in_a_row >= self.params.collision_streak:
                self.hold_until = self.now + self.params.retry_period
                self.warn('%d COLLISIONs in a row (%s): the arm may be stuck; the next command in %.0f s' % (
                    self.collisions_in_a_row, report.detail or 'no detail', self.params.retry_period))
        elif report.outcome != m.REJECTED:
            self.collisions_in_a_row = 0
            self.hold_until = None
        if report.outcome == m.DONE:
            self.info('%r done' % task)
            self._done(task, comp)
        elif report.outcome == m.FAILED_GRASP:
            comp.grasp_failures += 1
            if comp.grasp_failures >= self.params.max_grasp_failures:
                comp.status = UNREACHABLE
                self._reindex(comp)
                self._drop(task, '%s failed to grasp %s %d times: unreachable until it moves' % (
                    name, comp.id, comp.grasp_failures))
            else:
                self.info('%s on %s (%d): wait for an update that mentions it, then retry' % (
                    name, comp.id, comp.grasp_failures))
                self.agenda.set_status(task, ag.EXECUTABLE)
                task.waiting_for_update = True
                task.blocked_until = self.now + self.params.grasp_retry_timeout
                self._grasp_waits.add(task.id)
        elif report.outcome == m.COLLISION:
            self._collision(task, report)
        elif report.outcome == m.UNREACHABLE_OBJECT:
            comp.status = UNREACHABLE
            self._reindex(comp)
            self._drop(task, '%s: %s cannot be reached where it is; not offered until it moves' % (name, comp.id))
        elif report.outcome == m.UNREACHABLE_LOCATION:
            if task.kind == ag.INSTALL_COMPONENT:
                # the compartment waits before it is tried again, twice as long each time in a row (what
                # TLRPS cannot reach now, an obstacle it marked where the arm ran into something unseen,
                # stays so for minutes): no loop of picks put back at once
                cpt = self.compartments.get(task.compartment)
                wait = 0.0
                if cpt is not None:
                    cpt.unreachable += 1
                    wait = self.params.retry_period * min(2 ** (cpt.unreachable - 1), self.params.unreachable_backoff)
                    cpt.unreachable_until = self.now + wait
                self._drop(task, '%s: %s cannot be reached; no install into it for %.0f s' % (
                    name, task.compartment, wait))
            else:
                # the spot TLRPS names, or else the one CSR sent, in whichever area holds it
                areas = [a for a in (self.scrap, self.staging, self.store) if a is not None]
                for x, y in ((report.x, report.y), (task.x, task.y)):
                    if any(a.mark_unusable(x, y, 0.005) for a in areas):
                        break
                self.info('%s: (%.3f, %.3f) is not used again; %r will choose another spot' % (
                    name, report.x, report.y, task))
                self.agenda.set_status(task, ag.EXECUTABLE)
        elif report.rejection in m.TRANSIENT_REJECTIONS:
            # a passing cause, not a wrong command: the task stays and goes again once it is gone
            if report.rejection == m.REJECTED_NOT_IN_CONTROL:
                self.set_control('user')
                task.blocked_until = None
            else:
                task.blocked_until = self.now + self.params.busy_retry
                if report.rejection == m.REJECTED_BUSY:
                    # TLRPS is at another command: no task's command goes before busy_retry, not only
                    # this one's (another would be refused the same way). Not ready with an object in
                    # the hand is another matter: its put-down goes at once.
                    self.hold_until = max(self.hold_until or 0.0, task.blocked_until)
            self.info('REJECTED %r for a passing cause (%s): it goes again' % (task, report.detail or 'no detail'))
            self.agenda.set_status(task, ag.EXECUTABLE)
        else:
            if comp is not None:
                comp.refused = True
                self._reindex(comp)
            self.warn('REJECTED %r: %s' % (task, report.detail or 'no detail'))
            self._drop(task, 'TLRPS rejected it; %s is not offered until it moves' % task.component)

    def _done(self, task, comp):
        self._finish(task)
        if comp is not None:
            comp.task = self._handed_back(task, comp)
            comp.grasp_failures = 0
        if task.kind == ag.INSTALL_COMPONENT:
            cpt = self.compartments[task.compartment]
            cpt.unreachable, cpt.unreachable_until = 0, None
            comp.x, comp.y = cpt.x, cpt.y
            self.occupancy.place(comp)
            if comp.location != TABLE and comp.location != cpt.id:
                self._leaves(self.compartments[comp.location], comp)
            self._arrives_in(cpt, comp)
        elif task.kind in (ag.DEINSTALL_COMPONENT, ag.MOVE_COMPONENT):
            after = self.agenda.get(task.after) if task.after else None
            if after is not None and after.kind == ag.DEINSTALL_COMPONENT and after.component == comp.id:
                comp.worn = not comp.failed   # the put-down of a component being deinstalled ends its deinstall
            comp.x, comp.y = task.x, task.y
            self.occupancy.place(comp)
            was = comp.location
            comp.location = TABLE
            if task.kind == ag.DEINSTALL_COMPONENT:
                comp.worn = not comp.failed
            if getattr(task, 'discard', False):
                comp.discarded = True   # a surplus spare put into the scrap area to make room (_make_room)
            if comp.failed:
                comp.status = FAILED
            else:
                comp.status = REMOVED if comp.worn else NEW
            self._reindex(comp)
            if was != TABLE:
                self._leaves(self.compartments[was], comp)
            self._advertise(comp)
            sup = self.agenda.get(task.supertask) if task.supertask else None
            if sup is not None:
                self._unblock(sup)

    def _collision(self, task, report):
        held = self.components.get(self.in_hand) if self.in_hand else None
        if held is not None and held.present and task.kind == ag.MOVE_COMPONENT and task.component == held.id:
            # the put-down itself (or a move of the held object) collided: not another one at once
            self._retry_later(task, report)
            return
        if held is not None and held.present:
            # the paper's TLRPS (~recovery:=hold) keeps the object in the hand: put it down first (now),
            # then the task goes on from where the object then is
            task.retries += 1
            if task.retries > self.params.max_retries:
                self._drop(task, 'COLLISION with %s in the hand, %d times' % (held.id, task.retries))
                return
            self.info('COLLISION with %s in the hand: put it down (now), then %r goes on' % (held.id, task))
            move = self._new_primitive(ag.MOVE_COMPONENT, ag.NOW, task, held.id)
            move.after = task.id if task.component == held.id else None
            held.task = move.id
            self._reindex(held)
            self.agenda.set_status(task, ag.EXECUTABLE)
            task.blocked_until = float('inf')   # until the put-down is done
            return
        blocker = self.components.get(report.object_in_path)
        if (blocker is not None and blocker.present and blocker.location == TABLE and blocker.id != task.component
                and task.kind in (ag.DEINSTALL_COMPONENT, ag.MOVE_COMPONENT)
                and math.hypot(blocker.x - task.x, blocker.y - task.y) < self.clearance):
            # the part lies where CSR chose to put this one (it came, a spare delivered say, after the
            # choice and before CSR heard of it): another free place, now, rather than move that part
            # out of the way, which put it on its own spot again with a whole pick and place
            task.retries += 1
            if task.retries > self.params.max_retries:
                self._drop(task, 'COLLISION: every place chosen was taken, %d times' % task.retries)
                return
            self.info('COLLISION: %s lies where %r was to put %s: another place, now' % (
                blocker.id, task, task.component))
            self.agenda.set_status(task, ag.EXECUTABLE)
            task.blocked_until = self.now
            return
        # a blocker CSR knows it cannot reach where it is (UNREACHABLE_OBJECT, or refused) is not moved:
        # its move would fail at once, and the next COLLISION make another (busy, seed 10: 200 commands
        # in 0.2 s of plant time); the task retries later, as for a blocker CSR cannot move
        if (blocker is not None and blocker.present and blocker.status not in (HELD, UNREACHABLE)
                and not blocker.refused and blocker.location == TABLE
                and blocker.id != task.component and not self._clears_way_for(task, blocker.id)):
            self.info('COLLISION: %s blocks %r: move it to a free staging spot (now), then retry' % (
                blocker.id, task))
            move = self._new_primitive(ag.MOVE_COMPONENT, ag.NOW, task, blocker.id)
            holder = self.agenda.get(blocker.task) if blocker.task else None
            blocker.task = move.id   # first: the holder must not find the same spare again
            self._reindex(blocker)
            if holder is not None and holder.needs_resource and holder.new_component == blocker.id:
                holder.new_component = ''
                self._find_resource(holder)
            elif holder is not None:
                move.after = holder.id   # an install or move of its own: it goes on once this is done
            self.agenda.set_status(task, ag.EXECUTABLE)
            task.blocked_until = float('inf')   # until the move is done
            return
        self._retry_later(task, report)

    def _retry_later(self, task, report):
        """A COLLISION CSR cannot clear: the task goes again after retry_period, max_retries times."""
        task.retries += 1
        if task.retries > self.params.max_retries:
            comp = self.components.get(task.component)
            if (not report.object_in_path and comp is not None and comp.present and comp.location == TABLE
                    and comp.status != HELD):
                # the arm runs into something TLRPS does not see on the way to a part on the table (one
                # dropped onto it, say): that part is not offered again until it moves, so that another
                # spare can serve (without this, each new task on it collided max_retries times again)
                comp.status = UNREACHABLE
                self._reindex(comp)
                self._drop(task, 'COLLISION with something TLRPS does not see, on the way to %s, %d times: %s is '
                                 'not offered until it moves' % (comp.id, task.retries, comp.id))
                return
            self._drop(task, 'COLLISION with %s, which CSR cannot move, %d times' % (report.object_in_path or '?',
                                                                                   task.retries))
            return
        self.info('COLLISION with %s, which CSR cannot move: retry %r in %.0f s' % (
            report.object_in_path or '(unknown)', task, self.params.retry_period))
        self.agenda.set_status(task, ag.EXECUTABLE)
        task.blocked_until = self.now + self.params.retry_period

    def _clears_way_for(self, task, component):
        """True if task is a move out of the way of a task on `component` (so moving `component` away
        in turn would only move the two round each other): then it retries later instead."""
        sup = self.agenda.get(task.supertask) if task.kind == ag.MOVE_COMPONENT and task.supertask else None
        while sup is not None:
            if sup.component == component:
                return True
            sup = self.agenda.get(sup.supertask) if sup.kind == ag.MOVE_COMPONENT and sup.supertask else None
        return False

    def _heard_from_tlrps(self):
        if self.silent and self.active is not None:
            self.reissue = True
