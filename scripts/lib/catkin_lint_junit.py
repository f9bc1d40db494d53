#!/usr/bin/python3
"""Runs Debian's catkin_lint on the workspace's packages and writes its verdict as JUnit XML, one test
case per package, so that scripts/test counts it with the other suites.

    catkin_lint_junit.py SRC_DIR OUT_XML [LEVEL]

LEVEL is catkin_lint's -W level (default 1: errors and warnings; notices need 2). A package passes
when catkin_lint reports no error and no warning in it; a failed case lists each problem with its
file and line. Exit status 0 when every package passed, 1 otherwise (2 when catkin_lint could not run).
"""
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET


def packages(src):
    """The names of the catkin packages under src (each folder with a package.xml, links followed)."""
    names = []
    for dirpath, dirs, files in os.walk(src, followlinks=True):
        if 'package.xml' in files:
            names.append(ET.parse(os.path.join(dirpath, 'package.xml')).getroot().findtext('name'))
            dirs[:] = []
        dirs[:] = [d for d in dirs if not d.startswith('.')]
    return sorted(names)


def problems(src, level):
    """catkin_lint's errors and warnings (and notices at level 2) by package."""
    run = subprocess.run(['catkin_lint', '-W%d' % level, '--json', src], capture_output=True, text=True)
    try:
        report = json.loads(run.stdout)
    except ValueError:
        raise RuntimeError('catkin_lint gave no report (exit %d): %s' % (run.returncode, run.stderr.strip()))
    found = {}
    for kind in ('errors', 'warnings', 'notices'):
        for p in report.get(kind, []):
            loc = p.get('location', {})
            where = loc.get('file', '')
            if loc.get('line'):
                where += '(%d)' % loc['line']
            found.setdefault(loc.get('package', '?'), []).append(
                '%s: %s: %s [%s]' % (where, kind[:-1], p.get('text', ''), p.get('id', '')))
    return found


def junit(names, found):
    suite = ET.Element('testsuite', name='catkin_lint', tests=str(len(names)))
    failures = 0
    for name in names + sorted(set(found) - set(names)):
        case = ET.SubElement(suite, 'testcase', classname='catkin_lint', name=name)
        if name in found:
            failures += 1
            ET.SubElement(case, 'failure', message='%d problems' % len(found[name])).text = \
                '\n'.join(found[name])
    suite.set('failures', str(failures))
    return ET.ElementTree(suite), failures


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    src, out = argv[1], argv[2]
    level = int(argv[3]) if len(argv) == 4 else 1
    try:
        found = problems(src, level)
    except (OSError, RuntimeError) as e:
        print('catkin_lint: %s' % e, file=sys.stderr)
        return 2
    names = packages(src)
    tree, failures = junit(names, found)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tree.write(out, encoding='utf-8', xml_declaration=True)
    for name in sorted(found):
        for line in found[name]:
            print('catkin_lint: %s: %s' % (name, line))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
