#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""trace_selftest.py — the trace scanner flags every form a cube-map value takes in an apitrace
dump, and nothing else (the check of the check for issue 4, part 1).

    trace_selftest.py PROGRAM          (PROGRAM = build/tests/trace/trace-selftest)

PROGRAM runs on the raw host under egltrace.so.  Between its markers (glClearColor with red
0.25, 0.5, 0.75) it makes calls that carry cube-map values — by name, as numbers in GLint,
GLfloat, GLdouble parameters and arrays, as enables, in shader text — then calls that carry the
same numbers as a size and as coordinates, and neighbouring non-cube enums.  Every call of the
first group (shader object plumbing aside) must be flagged, none of the second.
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import trace_scan  # noqa: E402

WRAPPERS = '/usr/lib/x86_64-linux-gnu/apitrace/wrappers'
PLUMBING = {'glCreateShader', 'glCompileShader', 'glDeleteShader', 'glGetError'}
MUST_BE_TRACED_CLEAN = ['glBufferData', 'glVertex2i', 'glTexGenfv', 'glShaderSource',
                        'glGetString']


def sections(calls):
    marks = [i for i, c in enumerate(calls)
             if c[1] == 'glClearColor' and c[2].startswith('red = 0.')]
    if len(marks) != 3:
        return None, None
    return calls[marks[0] + 1:marks[1]], calls[marks[1] + 1:marks[2]]


def main():
    prog = sys.argv[1]
    if not os.path.exists(os.path.join(WRAPPERS, 'egltrace.so')):
        print('SKIP: apitrace-tracers is not installed')
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, 'self.trace')
        env = dict(os.environ, TRACE_FILE=trace, LD_PRELOAD=os.path.join(WRAPPERS, 'egltrace.so'),
                   EGL_PLATFORM='surfaceless')
        p = subprocess.run([prog], env=env, capture_output=True, text=True)
        if p.returncode == 77:
            print(p.stdout.strip())
            return 77
        dump = subprocess.run(['apitrace', 'dump', '--verbose', '--color=never',
                               '--multiline=false', trace], capture_output=True, text=True)
    calls = trace_scan.parse_calls(dump.stdout.splitlines())
    bad, good = sections(calls)
    if bad is None:
        print('FAIL: the three markers are not in the trace (exit %s): %s' %
              (p.returncode, p.stderr[-300:]))
        return 1
    failures = []
    flagged_bad = 0
    for c in bad:
        if c[1] in PLUMBING:
            continue
        hits = trace_scan.scan_call(c[1], c[2])
        if hits:
            flagged_bad += 1
            print('flagged   %-60s %s' % (c[3][:60], sorted(set(h[0] for h in hits))))
        else:
            failures.append('not flagged: ' + c[3])
    for c in good:
        hits = trace_scan.scan_call(c[1], c[2])
        if hits:
            failures.append('flagged though clean: %s (%s)' % (c[3], hits))
    traced = set(c[1] for c in good)
    for f in MUST_BE_TRACED_CLEAN:
        if f not in traced:
            failures.append('%s is not in the clean part of the trace' % f)
    if flagged_bad < 18:
        failures.append('only %d forbidden calls in the trace, the program makes 18' % flagged_bad)
    for f in failures:
        print('FAIL: ' + f)
    if not failures:
        print('PASS: %d forbidden calls flagged, %d clean calls not flagged' %
              (flagged_bad, len(good)))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
