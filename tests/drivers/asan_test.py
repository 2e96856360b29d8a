#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""asan_test.py — the integration tests (a), (b), (e) through an ASan+UBSan build of the layer.

    asan_test.py --source SRCDIR --workdir DIR [--keep]

Configures a separate build directory (in a fresh temporary directory under DIR, reusing the
source tree) with -Db_sanitize=address,undefined, builds only libcubeshim.so and the
integration programs, and runs integration.py on them.  The sanitized layer is preloaded after
the ASan runtime — LD_PRELOAD="$(gcc -print-file-name=libasan.so) .../libcubeshim.so" — because
ASan must come first in the initial library list.  ASAN_OPTIONS=detect_leaks=0: Mesa's own
allocations at exit are not the layer's.  Any AddressSanitizer or UBSan report fails the test.
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cstdriver as d  # noqa: E402

PROGRAMS = ['cst-osmesa', 'cst-egl-linked', 'cst-egl-dlopen', 'cst-threads', 'cst-shared',
            'cubeshim-difftest']
RUNS = [
    ('osmesa-linked', 'cst-osmesa', ['--lookup', 'linked'], []),
    ('osmesa-getprocaddress', 'cst-osmesa', ['--lookup', 'gpa'], []),
    ('egl-linked', 'cst-egl-linked', ['--lookup', 'linked'], []),
    ('egl-dlopen-dlsym', 'cst-egl-dlopen', ['--lookup', 'dlsym'], []),
    ('lazy-egl-dlopen', 'cst-egl-dlopen', ['--lookup', 'dlsym', '--hidden-makecurrent'], []),
    ('threads', 'cst-threads', ['--iterations', '500'],
     ['--contexts', '2', '--env', 'GALLIUM_DRIVER=softpipe']),
    ('shared-contexts', 'cst-shared', [], ['--contexts', '2']),
]
SANITIZER_REPORT = r'ERROR: AddressSanitizer|runtime error:|ERROR: LeakSanitizer|SUMMARY: UndefinedBehavior'


def sh(cmd, what):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = p.stdout.decode(errors='replace')
    if p.returncode:
        raise d.Failure('%s failed (exit %d): %s\n%s' % (what, p.returncode, ' '.join(cmd), out[-4000:]))
    return out


def build(src, tmp):
    b = os.path.join(tmp, 'build-asan')
    sh(['meson', 'setup', b, src, '-Db_sanitize=address,undefined', '-Db_lundef=false'],
       'meson setup (sanitized)')
    targets = json.loads(sh(['meson', 'introspect', '--targets', b], 'meson introspect'))
    want = {}
    for t in targets:
        for f in t['filename']:
            base = os.path.basename(f)
            if base == 'libcubeshim.so' or base in PROGRAMS:
                want[base] = f
    missing = [n for n in ['libcubeshim.so'] + PROGRAMS if n not in want]
    if missing:
        raise d.Failure('the sanitized build has no target for %s' % missing)
    sh(['ninja', '-C', b] + [os.path.relpath(f, b) for f in want.values()], 'ninja (sanitized)')
    exports = os.path.join(b, 'src', 'exports_generated.txt')
    return want, exports


def asan_runtime():
    p = subprocess.run(['gcc', '-print-file-name=libasan.so'], stdout=subprocess.PIPE)
    path = p.stdout.decode().strip()
    if not os.path.isabs(path) or not os.path.exists(path):
        raise d.Skip('gcc knows no libasan.so (package libgcc-12-dev)')
    return os.path.realpath(path)


def replay_regressions(exe, layer, libasan, src, env):
    """The differential tester's regressions (tests/difftest/regress/*.seq) through the
    sanitized layer, each under the backend it names (the fault-injection ones are left to
    difftest-regressions): a use after free there need not crash a plain build (seed 66877's
    glCallLists read freed items and crashed only by luck of the allocator).  All files of a
    backend go to one process; it runs each sequence in a child of its own."""
    by_backend = {}
    for path in sorted(glob.glob(os.path.join(src, 'tests', 'difftest', 'regress', '*.seq'))):
        with open(path) as f:
            text = f.read()
        m = re.search(r'^# backend: (\w+)', text, re.M)
        backend = m.group(1) if m else 'clip'
        if backend != 'fault':
            by_backend.setdefault(backend, []).append(text)
    ok = True
    for backend, texts in sorted(by_backend.items()):
        renv = dict(env, LD_PRELOAD='%s %s' % (libasan, layer), CUBESHIM_BACKEND=backend,
                    LP_NUM_THREADS='0')
        p = subprocess.run([exe, '--exact-filtering', '--replay', '-'], env=renv,
                           input='\n---\n'.join(texts).encode(), stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
        out, err = p.stdout.decode(errors='replace'), p.stderr.decode(errors='replace')
        seqs = len(re.findall(r'^S ', out, re.M))
        bad = re.findall(r'^X .*$', out, re.M)
        report = re.search(SANITIZER_REPORT, err)
        good = p.returncode == 0 and not bad and not report and seqs > 0
        print('%s difftest regressions through %s: %d sequences%s' % (
            'ok  ' if good else 'FAIL', backend, seqs, '' if good else ' (exit %s)' % p.returncode))
        if not good:
            print('\n'.join(bad[:10]))
            print(err[-6000:])
            ok = False
    return ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--source', required=True)
    ap.add_argument('--workdir', required=True)
    ap.add_argument('--keep', action='store_true')
    a = ap.parse_args()
    libasan = asan_runtime()
    os.makedirs(a.workdir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix='asan-', dir=a.workdir)
    driver = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'integration.py')
    failed = []
    try:
        files, exports = build(os.path.abspath(a.source), tmp)
        env = dict(os.environ, ASAN_OPTIONS='detect_leaks=0:halt_on_error=1',
                   UBSAN_OPTIONS='halt_on_error=1:print_stacktrace=1')
        for name, prog, pargs, dargs in RUNS:
            cmd = [sys.executable, driver, '--layer', files['libcubeshim.so'], '--exports', exports,
                   '--preload-first', libasan, '--forbid', SANITIZER_REPORT] + dargs \
                  + ['--', files[prog]] + pargs
            p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
            out = p.stdout.decode(errors='replace')
            print('%s %s' % ('ok  ' if p.returncode == 0 else 'FAIL', name))
            if p.returncode:
                failed.append(name)
                print(out)
        if not replay_regressions(files['cubeshim-difftest'], files['libcubeshim.so'], libasan,
                                  os.path.abspath(a.source), env):
            failed.append('difftest-regressions')
    finally:
        if not a.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    if failed:
        raise d.Failure('through the sanitized layer: %s' % ', '.join(failed))


if __name__ == '__main__':
    d.main_wrapper(main)
