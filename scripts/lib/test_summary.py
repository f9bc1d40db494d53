#!/usr/bin/python3
"""Summarises the JUnit XML results under a directory: one line per suite, then 'N passed, N failed'.

Exit status: 0 when something passed and nothing failed, 1 otherwise. A suite whose result file is
missing or unreadable counts as one failure.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET


def suites(root):
    for dirpath, _, files in sorted(os.walk(root)):
        for name in sorted(files):
            if name.endswith('.xml'):
                yield os.path.join(dirpath, name)


def reason(element, width=300):
    """The line of a failure or error that says why: its last 'SomethingError: ...' or
    'SomethingException: ...' line (a Python traceback's), else its first line (rosunit's message,
    gtest's file and line); cut to width. So that a CI log that
    shows only this summary still says what went wrong."""
    text = (element.text or '') + '\n' + (element.get('message') or '')
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    lines = [l for l in lines if not l.startswith('Traceback (most recent call last)')]
    said = [l for l in lines if 'Error:' in l or 'Exception:' in l]
    line = said[-1] if said else (lines[0] if lines else '')   # rosunit: the message, then the traceback
    if not said and len(lines) > 1 and re.match(r'^\S+:\d+$', line):
        line += ' ' + lines[1]   # gtest: the file and line, then what failed
    return line if len(line) <= width else line[:width - 3] + '...'


def count(path):
    """(passed, failed, skipped, [(name, why)] of the failed cases) of one result file."""
    try:
        tree = ET.parse(path).getroot()
    except ET.ParseError as e:
        return 0, 1, 0, [('unreadable result file: %s' % e, '')]
    passed = failed = skipped = 0
    failed_names = []
    for case in tree.iter('testcase'):
        name = '%s.%s' % (case.get('classname', ''), case.get('name', ''))
        bad = case.find('failure') if case.find('failure') is not None else case.find('error')
        if bad is not None:
            failed += 1
            failed_names.append((name, reason(bad)))
        elif case.find('skipped') is not None or case.get('status') == 'notrun':
            skipped += 1
        else:
            passed += 1
    if passed + failed + skipped == 0:
        # a suite-level error with no cases (e.g. a test that crashed before reporting)
        errors = int(tree.get('errors', '0') or 0) + int(tree.get('failures', '0') or 0)
        if errors:
            failed, failed_names = errors, [('(suite error, no test cases reported)', '')]
    return passed, failed, skipped, failed_names


def main(root, runner_failed=False):
    total_passed = total_failed = total_skipped = 0
    if runner_failed:
        print('FAIL  runner    the test run stopped before every suite had run (see above)')
        total_failed += 1
    for path in suites(root):
        passed, failed, skipped, names = count(path)
        rel = os.path.relpath(path, root)
        tier = rel.split(os.sep)[-1].split('-')[0]
        if tier == 'rostest':
            # the launch-level wrapper: its passing case only says the test node reported; the cases
            # themselves are in the matching rosunit-*.xml. Count it only when it failed.
            passed = 0
        state = 'FAIL' if failed else ('PASS' if passed or tier == 'rostest' else 'EMPTY')
        line = '%-5s %-9s %-70s %3d passed, %d failed' % (state, tier, rel, passed, failed)
        if skipped:
            line += ', %d skipped' % skipped
        print(line)
        for n, why in names:
            print('        failed: %s' % n)
            if why:
                print('                %s' % why)
        total_passed += passed
        total_failed += failed
        total_skipped += skipped
    if total_skipped:
        print('%d skipped (disabled or not run)' % total_skipped)
    # the last line stays plain, whatever was skipped
    print('%d passed, %d failed' % (total_passed, total_failed))
    return 0 if total_passed > 0 and total_failed == 0 else 1


if __name__ == '__main__':
    args = [a for a in sys.argv[1:] if a != '--runner-failed']
    sys.exit(main(args[0] if args else 'build/test_results', '--runner-failed' in sys.argv[1:]))
