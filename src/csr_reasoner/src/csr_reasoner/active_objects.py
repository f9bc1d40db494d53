"""Active objects (paper, section 3.2.1): the components and compartments of CSR's component space
react to TLRPS's update messages. A component is added, moves, is deleted or fails; a compartment
installs what arrives in it, generates an immediate-repair when its component fails, an
await-component when it is empty, and its routine-replace when a component is installed. No ROS here.

ActiveObjects is one part of the Reasoner (reasoner.py), which holds the state it works on.
"""
from csr_reasoner import agenda as ag
from csr_reasoner import messages as m
from workcell_description.config import OBJECT_ID

from csr_reasoner.objects import (FAILED, HELD, NEW, OPERATING, REMOVED, TABLE, UNREACHABLE, Compartment,
                                  Component)


class ActiveObjects(object):
    """Update processing: each change of a TLRPS update goes to the active object it mentions."""

    def process_update(self, update):
        """Step (2): dispatch each change of the bracket to the object it mentions."""
        self.revision += 1
        self.now = max(self.now, update.stamp)
        self._heard_from_tlrps()
        if update.full:
            self.awaiting_full = None
        mentioned = set()
        for change in update.changes:
            if self._dispatch(change, update.full):
                mentioned.add(change.object)
        if update.full and self.workcell_seen:
            for comp in list(self.components.values()):
                if comp.id not in mentioned and comp.present and comp.status != HELD:
                    self.info('%s is missing from the full update: deleted' % comp.id)
                    self._on_delete(comp)
        if self.watch_since is None and self.workcell_seen:
            self.watch_since = self.now   # what this update brought is the stock at the start, not arrivals
        for tid in sorted(self._grasp_waits):
            task = self.agenda.get(tid)
            if task is None or update.full or task.component in mentioned:
                self._grasp_waits.discard(tid)
                if task is not None:
                    self._unblock(task)

    def _dispatch(self, ch, full):
        if ch.kind not in m.CHANGE_NAMES:
            self.error('update: unknown change kind %r for %r; ignored' % (ch.kind, ch.object))
            return False
        if not ch.finite():
            self.error('update: %s has a non-finite pose (%r, %r, %r); ignored' % (ch.object, ch.x, ch.y, ch.theta))
            return False
        if ch.object == 'workcell' or (ch.kind == m.ADD and ch.type == 'workcell'):
            if ch.kind == m.ADD:
                self._on_add_workcell()
            else:
                self.error('update: %s of the workcell is not supported; ignored' % m.CHANGE_NAMES[ch.kind])
            return True
        if ch.kind == m.FAIL:
            return self._on_fail(ch.object)
        if not self.workcell_seen:
            self.error('update: %s %s before the workcell was added; ignored' % (m.CHANGE_NAMES[ch.kind], ch.object))
            return False
        comp = self.components.get(ch.object)
        if ch.kind == m.ADD:
            match = OBJECT_ID.match(ch.object)
            if not match or match.group(1) not in self.types or (ch.type and ch.type != match.group(1)):
                self.error("update: Add of '%s' (type '%s'): not an id of a known component type; ignored"
                           % (ch.object, ch.type))
                return False
            if comp is not None and comp.present:
                if full:
                    self._on_move(comp, ch)
                    return True
                self.error('update: duplicate Add of %s, already known at (%.3f, %.3f); ignored'
                           % (ch.object, comp.x, comp.y))
                return False
            self._on_add(ch)
            return True
        if comp is None or not comp.present:
            self.error('update: %s of unknown object %s; ignored' % (m.CHANGE_NAMES[ch.kind], ch.object))
            return False
        if ch.kind == m.MOVE:
            self._on_move(comp, ch)
        else:
            self._on_delete(comp)
        return True

    def _on_add_workcell(self):
        if self.workcell_seen:
            return
        self.workcell_seen = True
        for k, cfg in enumerate(self.cfg.compartments):
            self.compartments[cfg.id] = Compartment(cfg, self._reserving, k)
        self.info('workcell: %d compartments' % len(self.compartments))
        for cpt in self.compartments.values():
            cpt.empty_since = self.now
        # empty compartments await components only once the initial update is processed
        self._empties_pending = True

    def _on_add(self, ch):
        comp = Component(ch.object, ch.object.rsplit('-', 1)[0], ch.x, ch.y, ch.theta)
        self._seq += 1
        comp.seq = self._seq
        self.occupancy.place(comp)
        self.components[comp.id] = comp
        cfg = self.cfg.compartment_at(ch.x, ch.y)
        if cfg is None:
            self.info('%s added on the table at (%.3f, %.3f): new' % (comp.id, ch.x, ch.y))
            if self.watch_since is not None:
                self.arrivals[comp.type] = self.arrivals.get(comp.type, 0) + 1
            self._reindex(comp)
            self._advertise(comp)
        else:
            self._arrives_in(self.compartments[cfg.id], comp)

    def _on_move(self, comp, ch):
        comp.moved(ch.x, ch.y, ch.theta)
        self.occupancy.place(comp)
        if comp.status == HELD:
            return
        cfg = self.cfg.compartment_at(ch.x, ch.y)
        where = cfg.id if cfg else TABLE
        if where == comp.location:
            self._reindex(comp)
            if where != TABLE:
                self._retry_stuck(self.compartments[where], comp)
            return
        self.info('%s moved from %s to %s' % (comp.id, comp.location, where))
        if comp.location != TABLE:
            self._leaves(self.compartments[comp.location], comp)
        comp.location = TABLE
        if cfg is None:
            if comp.status in (OPERATING, UNREACHABLE) and not comp.failed:
                comp.status = NEW
            self._reindex(comp)
            self._advertise(comp)
        else:
            self._arrives_in(self.compartments[cfg.id], comp)

    def _on_delete(self, comp):
        self.info('%s removed from the domain' % comp.id)
        was = comp.location
        comp.status = REMOVED
        comp.present = False
        self.occupancy.remove(comp)
        self._reindex(comp)
        if comp.task:
            task = self.agenda.get(comp.task)
            comp.task = 0
            if task is not None:
                if task.needs_resource and task.new_component == comp.id:
                    self._release(task, advertise=False)
                    self._find_resource(task)
                elif task is not self.active and not task.abstract:
                    self._drop(task, '%s is gone' % comp.id)
        for task in self._primitives(comp.id):   # a move out of the way, say, held by nobody
            if task is not self.active and self.agenda.get(task.id) is not None:
                self._drop(task, '%s is gone' % comp.id)
        if was != TABLE:
            comp.location = TABLE
            self._leaves(self.compartments[was], comp)

    def _on_fail(self, obj):
        cpt = self.compartments.get(obj)
        comp = None
        if cpt is not None:
            comp = self.components.get(cpt.component)
        else:
            comp = self.components.get(obj)
            cpt = self.compartments.get(comp.location) if comp is not None else None
        if comp is None or cpt is None or cpt.component != comp.id:
            self.error('update: Fail of %s, which is not a component installed in a compartment; ignored' % obj)
            return False
        deinstall = [t for t in self._primitives(comp.id) if t.kind == ag.DEINSTALL_COMPONENT]
        if comp.status == HELD or deinstall:
            # the arm has it, or is about to take it out: its compartment stops operating because of
            # that (TLRPS's flag), not because the component failed
            self.info('Fail of %s in %s while it is %s: no repair' % (
                comp.id, cpt.id, 'in the hand' if comp.status == HELD else 'being deinstalled'))
            return True
        if comp.status != FAILED:
            comp.status = FAILED
            comp.failed = True
            self.info('%s failed in %s: immediate-repair' % (comp.id, cpt.id))
            self._repair(cpt, comp)
        return True

    def _repair(self, cpt, comp, not_before=None):
        """The compartment of a failed component generates an immediate-repair (taking over a routine
        spare, or the spare the compartment already has reserved). not_before: a retry waits."""
        spare = ''
        old = self.agenda.get(cpt.task)
        if old is not None:
            if old.kind == ag.ROUTINE_REPLACE:
                spare = old.new_component
                self._release(old, advertise=False, keep=True)
            self._finish(old)
        repair = self._new_task(ag.IMMEDIATE_REPAIR, ag.ASAP, cpt, comp.id)
        repair.blocked_until = not_before
        if spare:
            self._allocate(repair, self.components[spare])
        elif not cpt.reserved:
            self._find_resource(repair)
        repair.status = ag.EXECUTABLE     # its test: the failed component is there to be removed
        self._to_act.add(repair.id)
        self.agenda.remerge(repair)
        self._index(repair)

    # ------------------------------------------------------------------ compartments

    def _arrives_in(self, cpt, comp):
        comp.location = cpt.id
        if cpt.component and cpt.component != comp.id:
            self.info('%s lies in %s, which holds %s: move it out (now)' % (comp.id, cpt.id, cpt.component))
            comp.status = NEW
            self._reindex(comp)
            self._move_out(comp, ag.NOW)
        elif not cpt.accepts_type(comp.type) or comp.failed or comp.worn:
            why = 'a %s is not accepted' % comp.type if not cpt.accepts_type(comp.type) else 'it is not usable'
            self.info('%s lies in %s but %s: move it out (now)' % (comp.id, cpt.id, why))
            if comp.status != FAILED:
                comp.status = NEW
            self._reindex(comp)
            self._move_out(comp, ag.NOW)
        else:
            self._install(cpt, comp)

    def _install(self, cpt, comp):
        """The compartment installs the component: it operates, and its routine-replace is scheduled."""
        if comp.task:
            holder = self.agenda.get(comp.task)
            comp.task = 0
            if holder is not None and holder is not self.active:
                if holder.needs_resource:
                    self._release(holder, advertise=False)
                    self._find_resource(holder)
                else:
                    self._drop(holder, '%s was installed by someone else' % comp.id)
        cpt.component = comp.id
        cpt.empty_since = None
        comp.status = OPERATING
        comp.location = cpt.id
        comp.install_time = self.now
        self._reindex(comp)
        if cpt.reserved and cpt.reserved != comp.id:
            self._unreserve(cpt)
        elif cpt.reserved == comp.id:
            cpt.reserved = ''
        old = self.agenda.get(cpt.task)
        if old is not None and old.kind == ag.AWAIT_COMPONENT:
            self._release(old)
            self._finish(old)
        for task in self._primitives(cpt.id):
            if task.kind == ag.INSTALL_COMPONENT and task is not self.active:
                self._drop(task, '%s now holds %s' % (cpt.id, comp.id))
        self.info('%s installed %s (operating)' % (cpt.id, comp.id))
        due = self.policy.routine_due(self.now, self.types[comp.type])
        if due is not None:
            rr = self._new_task(ag.ROUTINE_REPLACE, ag.NORMAL, cpt, comp.id, due=due)
            self._find_resource(rr)
            self._index(rr)

    def _leaves(self, cpt, comp):
        """The component is no longer in the compartment (taken out by us or by anyone)."""
        if cpt.component != comp.id:
            return
        cpt.component = ''
        cpt.empty_since = self.now
        old = self.agenda.get(cpt.task)
        if old is not None:
            if old.kind == ag.ROUTINE_REPLACE:
                self._release(old)
                self._finish(old)
            elif old.kind == ag.IMMEDIATE_REPAIR:
                if old.new_component:
                    self._reserve(cpt, old.new_component, old.priority, old.timestamp)
                    self._release(old, advertise=False, keep=True)
                self._finish(old)
        for task in self._primitives(comp.id):
            if task.kind == ag.DEINSTALL_COMPONENT and task is not self.active:
                self._drop(task, '%s already left %s' % (comp.id, cpt.id))
        self._empty(cpt)

    def _empty(self, cpt):
        """An empty compartment installs its reserved component if it is still there, else awaits one."""
        if cpt.component or self.agenda.get(cpt.task) is not None:
            return
        spare = self.components.get(cpt.reserved)
        if (spare is not None and spare.present and spare.status == NEW and spare.location == TABLE
                and not spare.refused):
            # asap at least, whoever reserved the spare: the compartment is empty, out of operation like
            # any other that awaits a component (a routine-replace's install goes before the next
            # routine deinstall: one swap is finished before another starts)
            priority = cpt.reserved_priority or ag.ASAP
            if ag.PRIORITY_RANK[priority] > ag.PRIORITY_RANK[ag.ASAP]:
                priority = ag.ASAP
            install = self._new_primitive(ag.INSTALL_COMPONENT, priority, None,
                                          spare.id, cpt.id, timestamp=cpt.reserved_timestamp)
            spare.task = install.id
            spare.reserved_for = ''
            cpt.reserved = ''
            self._reindex(spare)
            self.info('%s is empty: install its reserved %s' % (cpt.id, spare.id))
            return
        if cpt.reserved:
            self.info('%s is empty and its reserved %s is no longer available' % (cpt.id, cpt.reserved))
            self._unreserve(cpt)
        if any(t.kind == ag.INSTALL_COMPONENT for t in self._primitives(cpt.id)):
            return
        task = self._new_task(ag.AWAIT_COMPONENT, ag.ASAP, cpt, '', timestamp=cpt.empty_since)
        self.info('%s is empty: await-component' % cpt.id)
        self._find_resource(task)
        self._index(task)

    def _retry_stuck(self, cpt, comp):
        """A component seen again in place after its task was dropped: serve the compartment anew."""
        if self.agenda.get(cpt.task) is not None or cpt.component != comp.id:
            return
        if self._primitives(cpt.id):
            return
        if comp.status == FAILED:
            self.info('%s, failed, is in %s again: immediate-repair anew' % (comp.id, cpt.id))
            self._repair(cpt, comp)
