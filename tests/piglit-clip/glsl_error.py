#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""glsl_error.py — a GLSL program sampling an emulated cube map gets exactly one clear
`cubeshim: error:` line that suggests the native backend, and is not crashed (issue 4, part 6).

    glsl_error.py --launcher build/cubeshim --program build/tests/piglit-clip/glsl-cube [--backend clip]

The raw run is the control: there the program must read back the +X face's colour (so it
really samples a cube map from GLSL) and print no cubeshim line.  Through the backend: the log
line names it, exactly one `cubeshim: error:` line mentions GLSL or shaders and `native`, and the
program exits 0 (no signal, no abort).  Exit 77 when the backend is not built (the layer fell back).
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import backend_log  # noqa: E402

SKIP = 77


def run(cmd, env):
    try:
        p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return None, '', 'timed out'
    return p.returncode, p.stdout, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--launcher', required=True)
    ap.add_argument('--program', required=True)
    ap.add_argument('--backend', default='clip')
    a = ap.parse_args()
    env = dict(os.environ)
    for k in ('CUBESHIM_BACKEND', 'LD_PRELOAD', 'CUBESHIM_LOG'):
        env.pop(k, None)

    rc, out, err = run([a.program], env)
    print('--- raw host: exit %s\n%s%s' % (rc, out, err))
    if rc == SKIP:
        return SKIP
    m = re.search(r'center=(\S+) expected=(\S+)', out)
    if rc != 0 or not m or m.group(1) != m.group(2):
        print('FAIL: on the raw host the GLSL program does not read the +X face back: '
              'the control is broken')
        return 1

    rc, out, err = run([a.launcher, '--backend', a.backend, a.program], dict(env, CUBESHIM_LOG='1'))
    print('--- cubeshim --backend %s: exit %s\n%s%s' % (a.backend, rc, out, err))
    status, why = backend_log.verdict(err, a.backend)
    if status == 'skip':
        print('SKIP: ' + why)
        return SKIP
    failures = [] if status == 'ok' else [why]
    if rc != 0:
        failures.append('exit status %s (a negative status is the signal that killed it)' % rc)
    errs = backend_log.errors(err)
    if len(errs) != 1:
        failures.append('%d "cubeshim: error:" lines, expected exactly one' % len(errs))
    elif not re.search(r'GLSL|shader|samplerCube', errs[0], re.I) or 'native' not in errs[0]:
        failures.append('the error line does not name the cause (GLSL/shader) and suggest '
                        '"native": ' + errs[0])
    for f in failures:
        print('FAIL: ' + f)
    if not failures:
        print('PASS: one clear line through %s: %s' % (a.backend, errs[0]))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
