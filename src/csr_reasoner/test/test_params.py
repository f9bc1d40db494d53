#!/usr/bin/python3
"""csr_node's parameters (no master): config/csr.yaml names only parameters the node reads, with its
own defaults, and a name the node does not read is found."""
import os
import unittest

import yaml

from csr_reasoner.ros_interface import NodeParams, unknown_params

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'config', 'csr.yaml')


class TestParams(unittest.TestCase):

    def test_the_yaml_names_parameters_the_node_reads_with_its_defaults(self):
        with open(CONFIG) as f:
            values = yaml.safe_load(f)
        self.assertTrue(values)
        defaults = NodeParams()
        for name, value in values.items():
            self.assertIn(name, NodeParams.NAMES)
            self.assertEqual(value, getattr(defaults, name), name)

    def test_a_name_the_node_does_not_read_is_found(self):
        names = ['/csr/policy', '/csr/comand_timeout', '/csr/cycle_period', '/csr_markers/frame_id', '/csr',
                 '/csr/grasp/retry', '/use_sim_time', '/csrx/policy']
        self.assertEqual(unknown_params(names, '/csr', NodeParams.NAMES), ['comand_timeout', 'grasp'])
        self.assertEqual(unknown_params(names, '/csr/', NodeParams.NAMES), ['comand_timeout', 'grasp'])
        self.assertEqual(unknown_params(['/ns/csr/policy', '/ns/csr/x'], '/ns/csr', NodeParams.NAMES), ['x'])
        self.assertEqual(unknown_params([], '/csr', NodeParams.NAMES), [])


if __name__ == '__main__':
    unittest.main()
