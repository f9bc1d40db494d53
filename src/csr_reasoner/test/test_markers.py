"""csr_reasoner.markers without a master: each compartment state's colour, components by status, a
component no longer in the domain drawn no more, the agenda's first tasks as text."""
import unittest

import rospy
from visualization_msgs.msg import Marker
from workcell_msgs.msg import Agenda, AgendaTask, CompartmentState, ComponentState, WorkcellState

from csr_reasoner import markers


def cpt(cid, x, component='', status='', reserved=''):
    return CompartmentState(id=cid, x=x, y=0.0, accepts=['box'], component=component, component_status=status,
                            reserved_component=reserved)


class TestMarkers(unittest.TestCase):

    def scene(self):
        wc = WorkcellState()
        wc.header.stamp = rospy.Time(12.0)
        wc.compartments = [cpt('compartment-1-1', 0.18, 'box-1', 'operating'),
                           cpt('compartment-1-2', 0.24, 'box-2', 'failed'),
                           cpt('compartment-1-3', 0.30),
                           cpt('compartment-2-1', 0.36, reserved='box-9'),
                           cpt('compartment-2-2', 0.42, 'box-3', 'operating')]
        wc.components = [ComponentState(id='box-1', type='box', status='operating', x=0.18, location='compartment-1-1'),
                         ComponentState(id='box-2', type='box', status='failed', x=0.24, location='compartment-1-2'),
                         ComponentState(id='box-3', type='box', status='operating', x=0.42, location='compartment-2-2'),
                         ComponentState(id='box-9', type='box', status='new', x=0.1, y=0.2, location='table'),
                         ComponentState(id='box-7', type='box', status='removed', location='')]
        ag = Agenda()
        ag.tasks = [AgendaTask(id=4, kind='immediate-repair', status='executable', priority='now',
                               compartment='compartment-1-2', component='box-2', new_component='box-9'),
                    AgendaTask(id=2, kind='routine-replace', status='executable', priority='normal',
                               compartment='compartment-2-2', component='box-3'),
                    AgendaTask(id=1, kind='routine-replace', status='pending', priority='normal',
                               compartment='compartment-1-1', component='box-1')]
        return wc, ag

    def test_states_colours_components_and_agenda(self):
        wc, ag = self.scene()
        out = markers.belief_markers(wc, ag).markers
        self.assertEqual(out[0].action, Marker.DELETEALL, 'what CSR no longer has goes away')
        squares = dict((m.id, m) for m in out if m.ns == markers.NS_COMPARTMENTS)
        expect = ['operating', 'failed', 'empty', 'reserved', 'due']
        for i, state in enumerate(expect):
            rgb = markers.COMPARTMENT_COLOURS[state]
            self.assertEqual(markers.rgb_of(squares[i]), rgb, state)
            self.assertAlmostEqual(squares[i].pose.position.x, wc.compartments[i].x)
        labels = [m.text for m in out if m.ns == markers.NS_LABELS]
        self.assertIn('compartment-2-1\nbox reserved <- box-9', labels)
        self.assertIn('compartment-1-2\nbox failed', labels)
        texts = [m.text for m in out if m.ns == markers.NS_COMPONENTS and m.type == Marker.TEXT_VIEW_FACING]
        self.assertEqual(sorted(texts), ['box-1 operating', 'box-2 failed', 'box-3 operating', 'box-9 new'],
                         'box-7 left the domain: not drawn')
        new = [m for m in out if m.ns == markers.NS_COMPONENTS and m.type == Marker.CUBE and abs(m.pose.position.y - 0.2) < 1e-9]
        self.assertEqual(markers.rgb_of(new[0]), markers.STATUS_COLOURS['new'])
        agenda = [m.text for m in out if m.ns == markers.NS_AGENDA]
        self.assertEqual(agenda[0].split('\n'), ['agenda (3 tasks)',
                                                 '4 immediate-repair now executable compartment-1-2 box-2 <- box-9',
                                                 '2 routine-replace normal executable compartment-2-2 box-3',
                                                 '1 routine-replace normal pending compartment-1-1 box-1'])
        self.assertTrue(all(m.header.frame_id == 'table' for m in out))

    def test_without_an_agenda_nothing_is_due(self):
        wc, _ = self.scene()
        out = markers.belief_markers(wc, None, frame='world').markers
        squares = dict((m.id, m) for m in out if m.ns == markers.NS_COMPARTMENTS)
        rgb = markers.COMPARTMENT_COLOURS['operating']
        self.assertEqual(markers.rgb_of(squares[4]), rgb)
        self.assertEqual(out[-1].text, 'agenda (0 tasks)')
        self.assertEqual(out[1].header.frame_id, 'world')


if __name__ == '__main__':
    unittest.main()
