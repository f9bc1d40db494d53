"""CSR's belief as rviz markers (no node here: message in, message out). The paper's simulator gave CSR a
graphic interface; this is its ROS counterpart. From /csr/workcell and /csr/agenda:

  - each compartment a flat square coloured by its state: operating (green), failed (red), empty and
    waiting for a spare (grey), empty with a spare reserved for it (yellow), due for a routine
    replacement (blue: its routine-replace executable or under way), its label's types and its state
    as text;
  - each component CSR accounts for, on the table or in a compartment, a small marker coloured by its
    status (new, operating, failed, removed, held, unreachable) with its id;
  - the agenda's first tasks as text beside the bin, most important first.
"""
from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

NS_COMPARTMENTS, NS_LABELS, NS_COMPONENTS, NS_AGENDA = 'csr_compartments', 'csr_labels', 'csr_components', 'csr_agenda'
COMPARTMENT_COLOURS = {
    'operating': (0.1, 0.7, 0.2),
    'failed': (0.85, 0.1, 0.1),
    'empty': (0.5, 0.5, 0.5),
    'reserved': (0.95, 0.8, 0.1),
    'due': (0.2, 0.4, 0.9),
}
STATUS_COLOURS = {
    'new': (0.95, 0.95, 0.95), 'operating': (0.1, 0.7, 0.2), 'failed': (0.85, 0.1, 0.1),
    'removed': (0.45, 0.3, 0.2), 'held': (0.9, 0.5, 0.0), 'unreachable': (0.6, 0.0, 0.6),
}
AGENDA_LINES = 6


def compartment_state(c, components, due):
    """operating | failed | empty | reserved | due: what CSR believes of compartment c."""
    status = components.get(c.component, c.component_status) if c.component else ''
    if c.component and (status == 'failed' or c.component_status == 'failed'):
        return 'failed'
    if c.component:
        return 'due' if c.id in due else 'operating'
    return 'reserved' if c.reserved_component else 'empty'


def rgb_of(marker):
    """A marker's colour as the (r, g, b) of the tables above (ColorRGBA holds 32-bit floats)."""
    return tuple(round(v, 3) for v in (marker.color.r, marker.color.g, marker.color.b))


def _colour(rgb, a=0.8):
    return ColorRGBA(r=rgb[0], g=rgb[1], b=rgb[2], a=a)


def _marker(ns, mid, kind, frame, stamp, x, y, z, scale, rgb, text=''):
    m = Marker()
    m.header.frame_id = frame
    m.header.stamp = stamp
    m.ns, m.id, m.type, m.action = ns, mid, kind, Marker.ADD
    m.pose = Pose(position=Point(x=x, y=y, z=z), orientation=Quaternion(w=1.0))
    m.scale = Vector3(x=scale[0], y=scale[1], z=scale[2])
    m.color = _colour(rgb)
    m.text = text
    m.frame_locked = True
    return m


def belief_markers(workcell, agenda, frame='table', pitch=0.06):
    """The MarkerArray of CSR's belief: workcell a WorkcellState, agenda an Agenda (or None). Every
    marker of a namespace is deleted first (DELETEALL), so that what CSR no longer has goes away."""
    stamp = workcell.header.stamp
    out = MarkerArray()
    clear = Marker()
    clear.header.frame_id = frame
    clear.action = Marker.DELETEALL
    out.markers.append(clear)
    tasks = list(agenda.tasks) if agenda is not None else []
    # a routine-replace waits on the agenda (pending) from the install on; due once its time has come
    due = set(t.compartment for t in tasks if t.kind == 'routine-replace' and t.status in ('executable', 'active'))
    statuses = dict((k.id, k.status) for k in workcell.components)
    side = 0.8 * pitch
    for i, c in enumerate(workcell.compartments):
        state = compartment_state(c, statuses, due)
        out.markers.append(_marker(NS_COMPARTMENTS, i, Marker.CUBE, frame, stamp, c.x, c.y, 0.001,
                                   (side, side, 0.002), COMPARTMENT_COLOURS[state]))
        label = '%s\n%s %s%s' % (c.id, '/'.join(c.accepts), state,
                                 (' <- ' + c.reserved_component) if c.reserved_component else '')
        out.markers.append(_marker(NS_LABELS, i, Marker.TEXT_VIEW_FACING, frame, stamp, c.x, c.y - 0.4 * pitch, 0.06,
                                   (0, 0, 0.008), (1.0, 1.0, 1.0), label))
    k = 0
    for comp in workcell.components:
        if not comp.location:
            continue  # no longer in the domain
        shape = Marker.CYLINDER if comp.type == 'cylinder' else Marker.CUBE
        out.markers.append(_marker(NS_COMPONENTS, k, shape, frame, stamp, comp.x, comp.y, 0.05, (0.012, 0.012, 0.012),
                                   STATUS_COLOURS.get(comp.status, (1.0, 1.0, 1.0))))
        out.markers.append(_marker(NS_COMPONENTS, k + 1, Marker.TEXT_VIEW_FACING, frame, stamp, comp.x, comp.y, 0.065,
                                   (0, 0, 0.007), STATUS_COLOURS.get(comp.status, (1.0, 1.0, 1.0)),
                                   '%s %s' % (comp.id, comp.status)))
        k += 2
    if workcell.compartments:
        x = max(c.x for c in workcell.compartments) + pitch
        y = max(c.y for c in workcell.compartments)
        lines = ['agenda (%d tasks)' % len(tasks)]
        for t in tasks[:AGENDA_LINES]:
            what = ' '.join(a for a in (t.compartment, t.component, ('<- ' + t.new_component) if t.new_component else '') if a)
            lines.append('%d %s %s %s %s' % (t.id, t.kind, t.priority, t.status, what))
        out.markers.append(_marker(NS_AGENDA, 0, Marker.TEXT_VIEW_FACING, frame, stamp, x, y, 0.08, (0, 0, 0.008),
                                   (1.0, 1.0, 1.0), '\n'.join(lines)))
    return out
