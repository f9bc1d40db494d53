"""Tasks and the agenda manager (paper, section 3.2.2): tasks are created, merged into the agenda in
its order (status, priority, resources, time), tested and acted on; spares are reserved for a
compartment, advertised to pending tasks (advertise-available-resource), allocated, released and
usurped by a more important task. No ROS here.

AgendaManager is one part of the Reasoner (reasoner.py), which holds the state it works on; the
policy (policies.py) decides whether tasks keep their priorities and whether a task may usurp.
"""
from csr_reasoner import agenda as ag
from csr_reasoner.objects import FAILED, OPERATING


class AgendaManager(object):
    """The agenda manager's operations on the Reasoner's agenda and resources."""

    def _reserve(self, cpt, spare_id, priority, timestamp):
        if cpt.reserved and cpt.reserved != spare_id:
            self._unreserve(cpt)     # one reservation a compartment: the old spare is offered again
        cpt.reserved = spare_id
        cpt.reserved_priority = priority
        cpt.reserved_timestamp = timestamp
        spare = self.components.get(spare_id)
        if spare is not None:
            spare.task = 0
            spare.reserved_for = cpt.id
            self._reindex(spare)

    def _unreserve(self, cpt):
        spare = self.components.get(cpt.reserved)
        cpt.reserved = ''
        if spare is not None:
            spare.reserved_for = ''
            self._reindex(spare)
            self._advertise(spare)

    def _new_task(self, kind, priority, cpt, component, due=None, timestamp=None):
        priority = self.policy.priority(priority)
        task = ag.Task(self.agenda.new_id(), kind, priority, self.now if timestamp is None else timestamp,
                       compartment=cpt.id if cpt else '', component=component, due=due,
                       resource_measure=cpt.resource_measure if cpt else 0.0)
        if cpt is not None and kind in ag.ABSTRACT:
            cpt.task = task.id
        self.agenda.add(task)
        return task

    def _new_primitive(self, kind, priority, supertask, component, compartment='', x=0.0, y=0.0, timestamp=None):
        priority = self.policy.priority(priority)
        if timestamp is None:
            timestamp = supertask.timestamp if supertask is not None else self.now
        task = ag.Task(self.agenda.new_id(), kind, priority, timestamp, compartment=compartment,
                       component=component, x=x, y=y, supertask=supertask.id if supertask else None)
        task.status = ag.EXECUTABLE
        if supertask is not None:
            supertask.subtasks.append(task.id)
        self.agenda.add(task)
        for key in (component, compartment):
            if key:
                self._prims.setdefault(key, set()).add(task.id)
        return task

    def _primitives(self, key):
        """The primitive tasks on the agenda that act on this compartment or component."""
        return [self.agenda.get(tid) for tid in sorted(self._prims.get(key, ())) if self.agenda.get(tid) is not None]

    def _finish(self, task):
        """The task is done (or dropped): off the agenda and out of the indexes."""
        task.status = ag.DONE
        for key in (task.component, task.compartment):
            ids = self._prims.get(key)
            if ids is not None:
                ids.discard(task.id)
                if not ids:
                    del self._prims[key]
        self._grasp_waits.discard(task.id)
        self.waiting.remove(task)
        self.holders.remove(task)
        self.agenda.remove(task)
        cpt = self.compartments.get(task.compartment)
        if cpt is not None and cpt.task == task.id:
            cpt.task = 0

    def _drop(self, task, why, retry=True):
        """The task ends unfinished: it releases what it holds, and the compartment it served is
        served anew (retry: not before retry_period, so that a refusal does not loop)."""
        self.info('drop %r: %s' % (task, why))
        comp = self.components.get(task.component)
        if comp is not None and comp.task == task.id:
            comp.task = self._handed_back(task, comp)
            self._reindex(comp)
        self._finish(task)
        if task.kind == ag.INSTALL_COMPONENT:
            cpt = self.compartments.get(task.compartment)
            if cpt is not None and not cpt.component:
                self._empty(cpt)
            if comp is not None:
                self._advertise(comp)
        for tid in task.subtasks:
            sub = self.agenda.get(tid)
            if sub is not None and sub is not self.active:
                self._drop(sub, 'its supertask was dropped')
        sup = self.agenda.get(task.supertask) if task.supertask else None
        if sup is not None and task.kind == ag.MOVE_COMPONENT:
            self._unblock(sup)
        if task.kind == ag.DEINSTALL_COMPONENT:
            self._serve_again(task.compartment, task.component, retry)
        elif task.needs_resource and task.new_component:
            self._release(task)

    def _handed_back(self, task, comp):
        """The task that holds the component once `task` lets it go: the one it was moved out of
        the way for (COLLISION), if that is still on the agenda, else none."""
        after = self.agenda.get(task.after) if task.after else None
        return after.id if after is not None and comp.id in (after.component, after.new_component) else 0

    def _serve_again(self, cpt_id, comp_id, retry):
        """A compartment whose deinstall was dropped: its reservation is offered again, and a component
        still installed there gets its immediate-repair (failed) or routine-replace (working) back."""
        cpt = self.compartments.get(cpt_id)
        comp = self.components.get(comp_id)
        if cpt is None or comp is None or not comp.present or cpt.component != comp.id:
            return   # the component left: the compartment is empty and installs its reserved spare
        if cpt.reserved:
            self._unreserve(cpt)
        if self.agenda.get(cpt.task) is not None:
            return
        not_before = self.now + self.params.retry_period if retry else self.now
        if comp.status == FAILED:
            self.info('%s: immediate-repair of %s again, not before %.0f s' % (cpt.id, comp.id, not_before))
            self._repair(cpt, comp, not_before=not_before)
        elif self.policy.routine_due(self.now, self.types[comp.type]) is not None:
            self.info('%s: routine-replace of %s again, due at %.0f s' % (cpt.id, comp.id, not_before))
            rr = self._new_task(ag.ROUTINE_REPLACE, ag.NORMAL, cpt, comp.id, due=not_before)
            self._find_resource(rr)
            self._index(rr)

    def _index(self, task):
        """Put a pending resource-needing task in the waiting or the holders index."""
        self.waiting.remove(task)
        self.holders.remove(task)
        if task.status != ag.PENDING or not task.needs_resource:
            return
        if task.new_component:
            self.holders.add(task, [self.components[task.new_component].type])
        else:
            cpt = self.compartments[task.compartment]
            self.waiting.add(task, cpt.accepts)

    def _rekeyed(self, task):
        self.waiting.rekey(task)
        self.holders.rekey(task)

    def _reindex(self, comp):
        """Keep the available-spares index in step with the component's availability."""
        pool = self.spares.setdefault(comp.type, {})
        if comp.available:
            pool[comp.id] = comp.seq
        else:
            pool.pop(comp.id, None)

    def _allocate(self, task, comp):
        task.new_component = comp.id
        comp.task = task.id
        self._reindex(comp)
        self._test(task)

    def _release(self, task, advertise=True, keep=False):
        """The task gives its spare back; unless keep, the spare is offered to others."""
        comp = self.components.get(task.new_component)
        task.new_component = ''
        if comp is not None and comp.task == task.id:
            comp.task = 0
            self._reindex(comp)
            if advertise and not keep:
                self._advertise(comp)

    def _free_spare(self, cpt):
        """A free spare the compartment accepts: the oldest of each accepted type is a candidate, and
        the policy picks among them (the oldest of all unless it knows better), or None."""
        candidates = []
        for t in cpt.accepts:
            pool = self.spares.get(t)
            if pool:
                candidates.append(self.components[min(pool, key=pool.get)])
        if not candidates:
            return None
        if len(candidates) == 1:
            return candidates[0]
        return self.policy.choose_spare(self, cpt, sorted(candidates, key=lambda c: c.seq))

    def _find_resource(self, task):
        """A task that needs a spare takes a free one, or usurps one from a less important task."""
        cpt = self.compartments[task.compartment]
        spare = self._free_spare(cpt)
        if spare is not None:
            self._allocate(task, spare)
        elif self.policy.usurps:
            self._usurp(task, cpt)
        self._index(task)

    def _usurp(self, task, cpt):
        """Back to front through the pending holders, stopping before any task more important than this."""
        victim = None
        for t in cpt.accepts:
            holder = self.holders.last(t)
            if holder is not None and holder is not task and self.agenda.before(task, holder):
                if victim is None or self.agenda.before(victim, holder):
                    victim = holder
        if victim is None:
            return self._usurp_reservation(task, cpt)
        spare = self.components[victim.new_component]
        self.info('%r usurps %s from %r' % (task, spare.id, victim))
        self._release(victim, advertise=False)
        self._index(victim)
        self._allocate(task, spare)
        return True

    def _usurp_reservation(self, task, cpt):
        """A compartment whose routine-replace has acted but whose deinstall is not issued yet still
        works with its old component: a more important task takes its reserved spare, the deinstall is
        dropped and the routine-replace waits for another spare. (Two routine replacements due together,
        the first one's spare gone: the first compartment, empty, takes the second one's.)"""
        rank = ag.PRIORITY_RANK[task.priority]
        for cid in sorted(self._reserving, key=self._reserving.get):   # only the reserving ones, in workcell order
            other = self.compartments[cid]
            spare = self.components.get(other.reserved)
            if (other is cpt or spare is None or not cpt.accepts_type(spare.type) or not spare.usable
                    or ag.PRIORITY_RANK.get(other.reserved_priority, 2) <= rank):
                continue
            comp = self.components.get(other.component)
            if comp is None or comp.status != OPERATING:
                continue
            deinstalls = [t for t in self._primitives(comp.id)
                          if t.kind == ag.DEINSTALL_COMPONENT and t.status != ag.ACTIVE]
            if not deinstalls:
                continue
            self.info('%r usurps %s, reserved for %s, whose deinstall is not issued yet' % (task, spare.id, other.id))
            other.reserved = ''
            spare.reserved_for = ''
            self._reindex(spare)
            self._allocate(task, spare)   # first: the routine-replace made again must not find it free
            for d in deinstalls:
                self._drop(d, '%s keeps %s: its spare went to %s' % (other.id, comp.id, cpt.id), retry=False)
            return True
        return False

    def _advertise(self, comp):
        """advertise-available-resource: offer to the most important pending task whose compartment accepts it."""
        if not comp.available:
            return
        task = self.waiting.first(comp.type)
        if task is None:
            return
        self.info('%s offered to %r' % (comp.id, task))
        self._allocate(task, comp)
        self._index(task)

    def _test(self, task):
        """An abstract task's test: routine-replace when its time has come and it has a spare; await when it has one."""
        if task.status != ag.PENDING:
            return
        ready = False
        if task.kind == ag.ROUTINE_REPLACE:
            ready = bool(task.new_component) and self.now >= task.due
        elif task.kind == ag.AWAIT_COMPONENT:
            ready = bool(task.new_component)
        if ready:
            self.agenda.set_status(task, ag.EXECUTABLE)
            self._to_act.add(task.id)
            self._index(task)

    def _act(self, task):
        """An executable abstract task becomes active and acts; it is then done (one step at a time)."""
        cpt = self.compartments[task.compartment]
        if task.kind == ag.ROUTINE_REPLACE:
            self._reserve(cpt, task.new_component, task.priority, task.timestamp)
            self.info('routine-replace of %s in %s: deinstall it, %s reserved' % (task.component, cpt.id,
                                                                                 task.new_component))
            task.new_component = ''
            self._new_primitive(ag.DEINSTALL_COMPONENT, task.priority, task, task.component, cpt.id)
        elif task.kind == ag.IMMEDIATE_REPAIR:
            if task.new_component:
                self._reserve(cpt, task.new_component, task.priority, task.timestamp)
                task.new_component = ''
            deinstall = self._new_primitive(ag.DEINSTALL_COMPONENT, task.priority, task, task.component, cpt.id)
            if task.blocked_until is not None and task.blocked_until > self.now:
                deinstall.blocked_until = task.blocked_until   # a retry after a dropped deinstall
            self.info('immediate-repair of %s: deinstall it to the scrap area%s' % (
                cpt.id, ', %s reserved' % cpt.reserved if cpt.reserved else ', no spare yet'))
        elif task.kind == ag.AWAIT_COMPONENT:
            spare = self.components[task.new_component]
            task.new_component = ''
            install = self._new_primitive(ag.INSTALL_COMPONENT, task.priority, task, spare.id, cpt.id)
            spare.task = install.id
            self._reindex(spare)
        cpt.task = 0
        self._finish(task)

    def _move_out(self, comp, priority, supertask=None):
        task = self._new_primitive(ag.MOVE_COMPONENT, priority, supertask, comp.id)
        if not comp.task:
            comp.task = task.id   # so that the move is dropped if the component goes away first
        return task

    def _unblock(self, task):
        task.blocked_until = None
        task.waiting_for_update = False
