"""TLRPS's exceptions (paper, section 2.2.2): how CSR takes a report that ends the command in
flight. DONE completes the primitive task; FAILED_GRASP retries once an update mentions the object;
COLLISION moves a blocking component out of the way (or retries later); UNREACHABLE_OBJECT and
UNREACHABLE_LOCATION stop offering the object or the spot; REJECTED drops the task. No ROS here.

TlrpsExceptions is one part of the Reasoner (reasoner.py), which holds the state it works on.
"""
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
        task = self.commands.pop(report.command_id, None)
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
        comp = self.components.get(task.component)
        if comp is not None and comp.status == HELD:
            comp.status = comp.before_held
        name = m.OUTCOME_NAMES[report.outcome]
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
                self._drop(task, '%s: %s cannot be reached' % (name, task.compartment))
            else:
                spots = self.scrap if task.kind == ag.DEINSTALL_COMPONENT and comp.failed else self.staging
                if not (self.scrap.mark_unusable(report.x, report.y, 0.005)
                        or self.staging.mark_unusable(report.x, report.y, 0.005)):
                    spots.mark_unusable(task.x, task.y, 0.005)
                self.info('%s: (%.3f, %.3f) is not used again; %r will choose another spot' % (
                    name, report.x, report.y, task))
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
            comp.task = 0
            comp.grasp_failures = 0
        if task.kind == ag.INSTALL_COMPONENT:
            cpt = self.compartments[task.compartment]
            comp.x, comp.y = cpt.x, cpt.y
            self.occupancy.place(comp)
            if comp.location != TABLE and comp.location != cpt.id:
                self._leaves(self.compartments[comp.location], comp)
            self._arrives_in(cpt, comp)
        elif task.kind in (ag.DEINSTALL_COMPONENT, ag.MOVE_COMPONENT):
            comp.x, comp.y = task.x, task.y
            self.occupancy.place(comp)
            was = comp.location
            comp.location = TABLE
            if task.kind == ag.DEINSTALL_COMPONENT:
                comp.worn = not comp.failed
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
        blocker = self.components.get(report.object_in_path)
        if (blocker is not None and blocker.present and blocker.status != HELD and blocker.location == TABLE
                and blocker.id != task.component):
            self.info('COLLISION: %s blocks %r: move it to a free staging spot (now), then retry' % (
                blocker.id, task))
            move = self._new_primitive(ag.MOVE_COMPONENT, ag.NOW, task, blocker.id)
            if blocker.task:
                holder = self.agenda.get(blocker.task)
                if holder is not None and holder.needs_resource:
                    self._release(holder, advertise=False)
                    self._find_resource(holder)
            blocker.task = move.id
            self._reindex(blocker)
            self.agenda.set_status(task, ag.EXECUTABLE)
            task.blocked_until = float('inf')   # until the move is done
            return
        task.retries += 1
        if task.retries > self.params.max_retries:
            self._drop(task, 'COLLISION with %s, which CSR cannot move, %d times' % (report.object_in_path or '?',
                                                                                   task.retries))
            return
        self.info('COLLISION with %s, which CSR cannot move: retry %r in %.0f s' % (
            report.object_in_path or '(unknown)', task, self.params.retry_period))
        self.agenda.set_status(task, ag.EXECUTABLE)
        task.blocked_until = self.now + self.params.retry_period

    def _heard_from_tlrps(self):
        if self.silent and self.active is not None:
            self.reissue = True
