#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""piglit_clip.py — a piglit test gives the same result through `cubeshim --backend clip` as on
the raw host, in the same run (issue 4, part 6).

    piglit_clip.py --launcher build/cubeshim [--backend clip] [--piglit-bin DIR] TEST [ARGS...]

Runs `PIGLIT_PLATFORM=surfaceless_egl TEST ARGS -auto -fbo` on the raw host, then through the
launcher with CUBESHIM_LOG=1.  Passes when the layer's log line names the backend asked for on
every context, no `cubeshim: error:` line was printed, and the `PIGLIT: {"result": ...}` line
and the exit status equal the raw host's.  Exit 77 (skip) when piglit or the test is not
installed, when the raw host itself skips (e.g. `cubemap npot` on a host without NPOT 2D
textures: piglit checks that on the raw host), or when the layer ran another backend (the
asked one is not built yet).
"""
import argparse
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import backend_log  # noqa: E402

RESULT_RE = re.compile(r'^PIGLIT: (\{.*"result".*\})\s*$')
SKIP = 77


def run(cmd, env, timeout):
    try:
        p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, '', 'timed out after %d s' % timeout
    return p.returncode, p.stdout, p.stderr


def result_of(stdout):
    for line in stdout.splitlines():
        m = RESULT_RE.match(line.strip())
        if m:
            try:
                return json.loads(m.group(1)).get('result')
            except ValueError:
                return 'unparsable: ' + line
    return None


def show(title, rc, out, err):
    print('--- %s: exit %s' % (title, rc))
    for line in (out + err).splitlines()[-15:]:
        print('    ' + line)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--launcher', required=True)
    ap.add_argument('--backend', default='clip')
    ap.add_argument('--piglit-bin', default='/usr/lib/x86_64-linux-gnu/piglit/bin')
    ap.add_argument('--timeout', type=int, default=120)
    ap.add_argument('test', nargs=argparse.REMAINDER)
    a = ap.parse_args()
    if not a.test:
        ap.error('no piglit test given')
    prog = os.path.join(a.piglit_bin, a.test[0])
    if not os.access(prog, os.X_OK):
        print('SKIP: %s is not installed (Debian package piglit)' % prog)
        return SKIP
    cmd = [prog] + a.test[1:] + ['-auto', '-fbo']
    env = dict(os.environ, PIGLIT_PLATFORM='surfaceless_egl')
    env.pop('CUBESHIM_BACKEND', None)
    env.pop('LD_PRELOAD', None)

    raw = run(cmd, env, a.timeout)
    raw_result = result_of(raw[1])
    show('raw host', *raw)
    if raw_result == 'skip':
        print('SKIP: the raw host skips %s, nothing to compare' % ' '.join(a.test))
        return SKIP
    if raw_result is None:
        print('FAIL: no PIGLIT result line from the raw host')
        return 1

    shim = run([a.launcher, '--backend', a.backend] + cmd, dict(env, CUBESHIM_LOG='1'), a.timeout)
    show('cubeshim --backend ' + a.backend, *shim)
    status, why = backend_log.verdict(shim[2], a.backend)
    if status == 'skip':
        print('SKIP: ' + why)
        return SKIP
    failures = [] if status == 'ok' else [why]
    errs = backend_log.errors(shim[2])
    if errs:
        failures.append('%d "cubeshim: error:" line(s), first: %s' % (len(errs), errs[0]))
    shim_result = result_of(shim[1])
    if shim_result != raw_result:
        failures.append('result %r through %s, %r on the raw host' %
                        (shim_result, a.backend, raw_result))
    if shim[0] != raw[0]:
        failures.append('exit status %s through %s, %s on the raw host' %
                        (shim[0], a.backend, raw[0]))
    for f in failures:
        print('FAIL: ' + f)
    if not failures:
        print('PASS: %s -> %r on the raw host and through %s (%s)' %
              (' '.join(a.test), raw_result, a.backend, why))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
