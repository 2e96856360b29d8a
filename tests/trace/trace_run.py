#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""trace_run.py — run programs through cubeshim with apitrace's tracer preloaded after it, and
check what reached the host (issue 4, part 1).

    trace_run.py --launcher build/cubeshim --backend clip --expect clean \
        [--conform build/conformance/cubeshim-conform --section tokens --section texgen ...]
        [--samples-dir build/samples --sample cubemap --sample 'envmap --mode normal' ...]
        [--keep DIR]

How the calls are captured (each fact measured on this machine, see tests/trace/README.md):

* LD_PRELOAD="libcubeshim.so:egltrace.so" (the launcher puts the layer first): the layer finds
  its host through dlsym(RTLD_NEXT, "eglGetProcAddress") / "glXGetProcAddressARB", which is the
  tracer's, so every host function in the layer's table is a tracer wrapper; the program's own
  gl* calls that the layer does not export resolve to the tracer's exports.  Both are recorded.
* OSMesa contexts resolve through OSMesaGetProcAddress, which the tracers do not wrap: the
  conformance runner runs with --context egl (surfaceless, traced by egltrace.so), the samples
  with --window (GLFW/GLX under an Xvfb started here, traced by glxtrace.so).
* apitrace loses the calls of a forked child (the runner's default): the runner runs with
  --no-fork, one process (and one TRACE_FILE) per section.

--expect clean: no hit at all (an emulating backend).  --expect hits: the negative control —
the same harness must find cube values of every kind outside the layer's probe (native
backend, or the raw host with --backend raw), which shows it can fail.
Exit 0 pass, 1 fail, 77 skip (the backend asked for is not built: the layer ran another one).
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', 'piglit-clip'))
import backend_log  # noqa: E402
import trace_scan   # noqa: E402

WRAPPERS = '/usr/lib/x86_64-linux-gnu/apitrace/wrappers'
SKIP = 77
CONTROL_KINDS = ('target', 'enable', 'texgen', 'query')
HOST_2D_UPLOAD = re.compile(r'^\d+ gl(Tex|CopyTex)(Sub)?Image2D\(target = GL_TEXTURE_2D,')


class Xvfb:
    """An Xvfb on a free display (-displayfd), stopped by its PID."""

    def __init__(self):
        self.proc = None
        self.display = None

    def start(self):
        if not shutil.which('Xvfb'):
            return 'Xvfb is not installed (Debian package xvfb)'
        r, w = os.pipe()
        self.proc = subprocess.Popen(
            ['Xvfb', '-displayfd', str(w), '-noreset', '-nolisten', 'tcp',
             '-screen', '0', '1024x768x24'], pass_fds=(w,),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(w)
        with os.fdopen(r) as f:
            num = f.readline().strip()
        if not num.isdigit():
            self.stop()
            return 'Xvfb did not report a display'
        self.display = ':' + num
        return None

    def stop(self):
        if self.proc and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        self.proc = None


def run_traced(cmd, tracer, trace_file, backend, launcher, extra_env, timeout):
    env = dict(os.environ, TRACE_FILE=trace_file, CUBESHIM_LOG='1', EGL_PLATFORM='surfaceless')
    env.update(extra_env)
    for k in ('CUBESHIM_BACKEND', 'LD_PRELOAD'):
        env.pop(k, None)
    env['LD_PRELOAD'] = os.path.join(WRAPPERS, tracer)
    full = cmd if backend == 'raw' else [launcher, '--backend', backend] + cmd
    t0 = time.time()
    try:
        p = subprocess.run(full, env=env, capture_output=True, text=True, timeout=timeout)
        rc, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, out, err = 'timeout', (e.stdout or b'').decode(errors='replace'), \
            (e.stderr or b'').decode(errors='replace')
    return rc, out, err, time.time() - t0


def dump(trace_file, dump_file):
    if not os.path.exists(trace_file) or os.path.getsize(trace_file) < 16:
        return 'no trace written (%s)' % trace_file
    with open(dump_file, 'w') as f:
        p = subprocess.run(['apitrace', 'dump', '--verbose', '--color=never', '--multiline=false',
                            trace_file], stdout=f, stderr=subprocess.PIPE, text=True)
    return None if p.returncode == 0 else 'apitrace dump failed: ' + p.stderr.strip()[-200:]


class Job:
    def __init__(self, label, cmd, tracer, env, done_check):
        self.label, self.cmd, self.tracer, self.env, self.done_check = \
            label, cmd, tracer, env, done_check


def conform_done(rc, out):
    """The runner got to the end of its plan (test failures are the suite's business)."""
    if rc not in (0, 1):
        return 'exit status %s' % rc
    if not re.search(r'^# \d+ tests: ', out, re.M):
        return 'no final summary line: the run stopped early'
    return None


def sample_done(rc, out):
    if rc != 0:
        return 'exit status %s' % rc
    if 'cubeshim-sample: name=' not in out:
        return 'no "cubeshim-sample:" line: the sample did not finish'
    return None


def make_jobs(a):
    jobs = []
    for s in a.section:
        jobs.append(Job('conform-' + s, [a.conform, '--context', 'egl', '--no-fork', '--quiet',
                                         '--filter', s + '.*'], 'egltrace.so', {}, conform_done))
    for s in a.sample:
        words = shlex.split(s)
        cmd = [os.path.join(a.samples_dir, words[0])] + words[1:] + \
            ['--window', '--frames', str(a.frames), '--size', a.size]
        jobs.append(Job('sample-' + '-'.join(w.lstrip('-') for w in words), cmd,
                        'glxtrace.so', {}, sample_done))
    return jobs


def check_job(job, a, tmp, problems, skips, totals):
    trace_file = os.path.join(tmp, job.label + '.trace')
    rc, out, err, secs = run_traced(job.cmd, job.tracer, trace_file, a.backend, a.launcher,
                                    job.env, a.timeout)
    if a.backend != 'raw':
        status, why = backend_log.verdict(err, a.backend)
        if status == 'skip':
            skips.append('%s: %s' % (job.label, why))
            return
        if status == 'fail':
            problems.append('%s: %s' % (job.label, why))
    incomplete = job.done_check(rc, out)
    if incomplete:
        problems.append('%s: %s; stderr tail: %s' % (job.label, incomplete,
                                                     ' | '.join(err.splitlines()[-3:])))
    dump_file = os.path.join(tmp, job.label + '.dump')
    bad = dump(trace_file, dump_file)
    if bad:
        problems.append('%s: %s' % (job.label, bad))
        return
    hits, calls = trace_scan.scan_file(dump_file)
    with open(dump_file, encoding='utf-8', errors='replace') as f:
        text = f.read()
    totals['calls'] += calls
    totals['uploads_2d'] += sum(1 for l in text.splitlines() if HOST_2D_UPLOAD.match(l))
    totals['current'] += len(re.findall(r'^\d+ (eglMakeCurrent|glXMakeCurrent|glXMakeContextCurrent)\(',
                                        text, re.M))
    if calls < 50:
        problems.append('%s: only %d calls traced: the tracer did not see the program' %
                        (job.label, calls))
    for h in hits:
        h['job'] = job.label
    totals['hits'] += hits
    probe = sum(1 for h in hits if h['probe'])
    print('%-40s %6.1f s %8d calls %6d hits (%d in the probe window) %s' %
          (job.label, secs, calls, len(hits), probe, trace_scan.summary(hits)))


def judge(a, problems, totals):
    hits = totals['hits']
    if totals['current'] == 0:
        problems.append('no MakeCurrent in any trace')
    if a.expect == 'clean':
        if a.backend != 'raw' and totals['uploads_2d'] == 0:
            problems.append('no host glTexImage2D/glTexSubImage2D/glCopyTexImage2D on '
                            'GL_TEXTURE_2D in any trace: the layer\'s own host calls are not '
                            'being recorded')
        if hits:
            probe = [h for h in hits if h['probe']]
            problems.append('%d cube-map values reached the host (%s); %d of them in the '
                            'layer\'s probe of a new context (src/layer/probe.c)'
                            % (len(hits), trace_scan.summary(hits), len(probe)))
            seen = set()
            for h in hits:
                key = (h['func'], h['what'], h['probe'])
                if key in seen:
                    continue
                seen.add(key)
                print('  HIT %s %s: %s' % (h['job'], '[probe]' if h['probe'] else '', h['line']))
                if len(seen) >= a.show:
                    break
    else:
        outside = [h for h in hits if not h['probe']]
        found = trace_scan.summary(outside)
        # The layer answers cube queries (binding, max size) itself even on native, so only
        # the raw host's trace must show queries.
        kinds = CONTROL_KINDS if a.backend == 'raw' else CONTROL_KINDS[:3]
        missing = [k for k in kinds if not found.get(k)]
        if missing:
            problems.append('negative control: no %s hit outside the probe window (found %s): '
                            'the harness would not see such a value' % (','.join(missing), found))
        else:
            print('negative control: the harness sees %s outside the probe' % found)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--launcher', required=True)
    ap.add_argument('--backend', required=True, help='clip, spheremap, paraboloid, native, or raw')
    ap.add_argument('--expect', choices=('clean', 'hits'), required=True)
    ap.add_argument('--conform')
    ap.add_argument('--section', action='append', default=[])
    ap.add_argument('--samples-dir')
    ap.add_argument('--sample', action='append', default=[])
    ap.add_argument('--frames', type=int, default=2)
    ap.add_argument('--size', default='128x128')
    ap.add_argument('--timeout', type=int, default=300)
    ap.add_argument('--keep', help='keep traces and dumps in this directory')
    ap.add_argument('--show', type=int, default=25)
    a = ap.parse_args()
    if not shutil.which('apitrace') or not os.path.exists(os.path.join(WRAPPERS, 'egltrace.so')):
        print('SKIP: apitrace or its tracers are not installed (apitrace, apitrace-tracers)')
        return SKIP
    if a.section and not (a.conform and os.access(a.conform, os.X_OK)):
        print('SKIP: the conformance runner is not built (%s)' % a.conform)
        return SKIP
    if a.sample and not (a.samples_dir and os.path.isdir(a.samples_dir)):
        print('SKIP: the samples are not built (%s)' % a.samples_dir)
        return SKIP
    tmp = a.keep or tempfile.mkdtemp(prefix='cubeshim-trace-')
    os.makedirs(tmp, exist_ok=True)
    problems, skips = [], []
    totals = {'calls': 0, 'uploads_2d': 0, 'current': 0, 'hits': []}
    xvfb = Xvfb()
    try:
        jobs = make_jobs(a)
        if a.sample:
            why = xvfb.start()
            if why:
                print('SKIP: ' + why)
                return SKIP
            for j in jobs:
                j.env['DISPLAY'] = xvfb.display
        for j in jobs:
            check_job(j, a, tmp, problems, skips, totals)
            if skips:
                break               # the backend is not built: every other job would skip too
    finally:
        xvfb.stop()
        if not a.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    if skips:
        print('SKIP: ' + skips[0] + (' (and %d more)' % (len(skips) - 1) if len(skips) > 1 else ''))
        return SKIP
    judge(a, problems, totals)
    print('%d calls traced, %d host 2D image uploads, %d MakeCurrent' %
          (totals['calls'], totals['uploads_2d'], totals['current']))
    for p in problems:
        print('FAIL: ' + p)
    if not problems:
        print('PASS: backend %s, expect %s' % (a.backend, a.expect))
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
