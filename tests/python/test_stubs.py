# SPDX-License-Identifier: MIT
"""The type hints (python/graspkit/*.pyi) name every public function and class of the
module, and parse."""
import ast
import os
import unittest

import graspkit
from graspkit import _graspkit, coco, cocoeval, mask

PACKAGE = os.path.dirname(graspkit.__file__)


def stub_names(name):
    with open(os.path.join(PACKAGE, name + '.pyi')) as f:
        tree = ast.parse(f.read())
    return {node.name for node in tree.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}


class Stubs(unittest.TestCase):
    def test_every_public_name_has_a_hint(self):
        for module, stub in [(_graspkit, '_graspkit'), (mask, 'mask'), (coco, 'coco'), (cocoeval, 'cocoeval')]:
            public = {n for n in dir(module) if not n.startswith('_') and callable(getattr(module, n))
                      and getattr(getattr(module, n), '__module__', module.__name__) in (module.__name__, None)}
            if module is _graspkit:
                public = {n for n in dir(module) if not n.startswith('_')}
            with self.subTest(stub):
                self.assertLessEqual(public - {'np', 'json', 'time', 'copy', 'datetime', 'contextlib', 'gc',
                                               'defaultdict', 'maskUtils'}, stub_names(stub) | {'COCO'})
        self.assertTrue(os.path.exists(os.path.join(PACKAGE, 'py.typed')))


if __name__ == '__main__':
    unittest.main()
