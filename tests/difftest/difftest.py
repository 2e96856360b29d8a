#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""difftest.py — differential testing of cubeshim against the raw host (issue 4, part 7).

    difftest.py run    --exe EXE --launcher L [--backend clip] [--seed S] [--count N]
                       [--batch B] [--out DIR] [--shrink] [--driver softpipe|llvmpipe]
    difftest.py replay --exe EXE --launcher L [--backend clip] FILE.seq...
    difftest.py shrink --exe EXE --launcher L [--backend clip] --seed S [--save NAME --why TEXT]
    difftest.py report [--seeds-max K] DIR...      # the merged report of runs' --out DIRs

The same sequences (tests/difftest/cubeshim-difftest, a seed each) run on the raw host and
through `cubeshim --backend B`; every op's glGetError list, every query result and the final
image are compared.  The rules (README.md says why):

* op results: equal as text.
* image (32x32 RGBA8): a pixel differs when a channel differs by more than 1/255.  Differing
  pixels are excused when they are at a face seam: the seam mask (the same sequence rendered
  with every cube face one flat value, colours white, fixed environment; --mask) has, in the
  3x3 neighbourhood of the pixel in either run, two covered values that differ.  Coverage (mask
  alpha) must be equal pixel for pixel: the emulation must be watertight.  In a sequence that
  enables GL_TEXTURE_CUBE_MAP_SEAMLESS, a pixel is at a seam too (in the seamless band) when the
  raw host run again with seamless filtering kept off (--no-seamless) draws it otherwise and B
  draws what that run draws: each face filtered on its own, as EXT_texture_cube_map specifies,
  where Mesa filters across faces.  Up to TIE_MAX other
  differing pixels are excused as texel ties when the pixel's value in B equals (within 2/255)
  one of its neighbours' values on the raw host.
* classification of a divergence, using a third run through the native backend (spec-correcting
  passthrough) with --notes: if native agrees with B and not with the raw host, and the
  sequence contains a documented Mesa deviation (conformance/expectations.txt) before the item —
  D1 a draw with an incomplete cube map enabled beside another target (native run's notes),
  D2 a bordered TexImage/CopyTexImage that succeeded, D3 a cube proxy TexImage2D compiled into
  a display list, D4 an empty face's TEXTURE_INTERNAL_FORMAT (raw says GL_RGBA, the spec 1),
  D5 Mesa's spurious INVALID_OPERATION in a COMPILE_AND_EXECUTE list, D6 the value Mesa's
  GetTexLevelParameterfv writes when it fails, D7 a face level's texels Mesa lost when the
  object's level 0 was specified, D8 the stale colour after a list with a colour array and then
  per-vertex colours, D9 a current value set before a glPopAttrib(CURRENT_BIT) that Mesa still
  draws with, D10 the stale current values after glCallLists of a list ending in a draw and a
  command, right after an array draw, D11 a current value queried in a COMPILE_AND_EXECUTE list
  after a draw in it, D12 what follows a call of a list that leaves Mesa inside a glBegin of
  its own, D13 a cube face from GL_BGRA data that Mesa samples with red and blue exchanged, D14
  a picture the raw host draws differently without the commands it refused, D15 a picture it
  draws differently when each called list's commands are given directly, D16 a glPushMatrix
  (glPopMatrix) of the texture matrix right after a change of it that followed a draw, which
  Mesa's next draw ignores, D19 a draw with an enabled cube map whose TEXTURE_BASE_LEVEL is
  above its TEXTURE_MAX_LEVEL and which is not cube complete (native run's notes), which Mesa
  samples, D17 a picture it draws differently with a glFlush after every glEnd
  and glRect (llvmpipe merges consecutive blocks into one draw), D18 a picture it draws
  differently with the active texture unit selected away and back before every draw (all
  fifteen found by this tester, README) —
  it is a HOST DEVIATION, not a failure.  Otherwise it is a failure: `backend` (native agrees
  with the raw host), `layer` (native agrees with B but no deviation explains it: a bug the
  backends share, or an undocumented Mesa deviation), `three-way`, or `crash`.

Exit 0 when no failure, 1 otherwise, 77 when the backend is not built (the layer ran another).
"""
import argparse
import fnmatch
import base64
import json
import os
import re
import subprocess
import sys
import tempfile
import time
import zlib
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'piglit-clip'))
import backend_log  # noqa: E402

TOL = 1             # per channel, in 1/255
TIE_TOL = 2
TIE_MAX = 4
MASK_DISTINCT = 6   # mask values differ by 16 per face; blends and rounding stay below 6
SKIP = 77
GL_RGBA = 6408

# ---------------------------------------------------------------------------------------------
# transcripts


class Seq:
    def __init__(self, seed):
        self.seed = seed
        self.ops = []          # (k, op text, result text)
        self.notes = []        # (k, text)
        self.image = None      # bytes, RGBA rows bottom first
        self.complete = False


def parse_transcript(text):
    """{seed: Seq} of a transcript; an incomplete last sequence (a crash) has complete=False."""
    seqs, cur = {}, None
    for line in text.splitlines():
        if line.startswith('S '):
            cur = Seq(int(line.split()[1]))     # `S SEED [generator=N]`
            seqs[cur.seed] = cur
        elif cur is None:
            continue
        elif line.startswith('E '):
            cur.complete = True
            cur = None
        elif line.startswith('I '):
            parts = line.split(' ', 3)
            raw = zlib.decompress(base64.b64decode(parts[3])) if len(parts) > 3 and parts[3] else b''
            cur.image = raw
        elif line.startswith('N '):
            k, _, rest = line[2:].partition(' ')
            cur.notes.append((int(k), rest))
        else:
            head, sep, res = line.partition(' | ')
            k, _, op = head.partition(' ')
            if k.isdigit():
                cur.ops.append((int(k), op, res if sep else ''))
    return seqs


# ---------------------------------------------------------------------------------------------
# running the program


class Runner:
    def __init__(self, a):
        self.a = a
        self.env = dict(os.environ)
        for k in ('CUBESHIM_BACKEND', 'LD_PRELOAD', 'CUBESHIM_LOG'):
            self.env.pop(k, None)
        if a.driver:
            self.env['GALLIUM_DRIVER'] = a.driver
        # llvmpipe: no rasterizer threads (a 32x32 frame gains nothing from them; 20% less CPU)
        self.env.setdefault('LP_NUM_THREADS', '0')
        self.seen_backends = set()

    def command(self, side, args):
        exe = [self.a.exe, '--seq-timeout', str(self.a.seq_timeout)] + self.a.gen_args + args
        if side == 'raw':
            return exe, dict(self.env)
        if side == 'fault':
            return exe, dict(self.env, LD_PRELOAD=self.a.preload, DT_FAULT=self.a.fault)
        env = dict(self.env, CUBESHIM_LOG='1')
        return [self.a.launcher, '--backend', side] + exe, env

    def run(self, side, args, stdin=None, timeout=None):
        cmd, env = self.command(side, args)
        try:
            # a hung sequence is killed by its own alarm (120 s); this bounds the whole batch
            p = subprocess.run(cmd, env=env, input=stdin, capture_output=True, text=True,
                               timeout=timeout or max(self.a.timeout, 30 * self.a.batch))
            out, err, rc = p.stdout, p.stderr, p.returncode
        except subprocess.TimeoutExpired as e:
            out = e.stdout.decode(errors='replace') if isinstance(e.stdout, bytes) else (e.stdout or '')
            err, rc = 'timeout', 'timeout'
        if side not in ('raw', 'fault'):
            self.seen_backends.update(backend_log.backends(err))
            status, why = backend_log.verdict(err, side)
            if status == 'skip':
                raise BackendMissing(why)
        return parse_transcript(out), rc, err

    def seeds(self, side, seed, count, extra=()):
        return self.run(side, ['--seed', str(seed), '--count', str(count)] + list(extra))

    def replay(self, side, texts, extra=()):
        return self.run(side, ['--replay', '-'] + list(extra), stdin='\n---\n'.join(texts) + '\n')


class BackendMissing(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# comparison


def px(img, x, y):
    o = 4 * (y * 32 + x)
    return img[o:o + 4]


def near(p, q, tol):
    return all(abs(a - b) <= tol for a, b in zip(p, q))


def neighbours(x, y):
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if (dx or dy) and 0 <= x + dx < 32 and 0 <= y + dy < 32:
                yield x + dx, y + dy


def seam_at(mask, x, y):
    """Two covered mask values that differ in the 3x3 neighbourhood of (x, y)."""
    vals = [px(mask, x, y)] + [px(mask, u, v) for u, v in neighbours(x, y)]
    covered = [p for p in vals if p[3] > 0]
    return any(not near(covered[0], p, MASK_DISTINCT) for p in covered[1:])


def enables_seamless(seq):
    """Whether any op of the sequence is glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS)."""
    for _, op, _ in seq.ops:
        w = op.split()
        if len(w) > 1 and w[0] == 'Enable' and w[1].lower() in ('gl_texture_cube_map_seamless',
                                                                '0x884f'):
            return True
    return False


def image_verdict(raw, other, masks=None, flat=None):
    """(ok, summary).  masks = (raw mask, other mask) or None (not computed yet); flat = the raw
    host's image with seamless filtering kept off (--no-seamless), for a sequence that enables
    it: a pixel where it differs from raw and other draws it is in the seamless band."""
    if raw is None or other is None or len(raw) != len(other):
        return False, 'image missing'
    diff = [(x, y) for y in range(32) for x in range(32)
            if not near(px(raw, x, y), px(other, x, y), TOL)]
    if not diff:
        return True, 'equal'
    if masks is None:
        return None, '%d pixels differ' % len(diff)
    mraw, moth = masks
    cover = [(x, y) for y in range(32) for x in range(32)
             if (px(mraw, x, y)[3] > 0) != (px(moth, x, y)[3] > 0)]
    seam, in_band, tie, bad = 0, 0, 0, []
    for x, y in diff:
        banded = flat is not None and px(flat, x, y) != px(raw, x, y) and \
            near(px(other, x, y), px(flat, x, y), TOL)
        if banded or seam_at(mraw, x, y) or seam_at(moth, x, y):
            seam += 1
            in_band += banded
        elif any(near(px(other, x, y), px(raw, u, v), TIE_TOL) for u, v in neighbours(x, y)):
            tie += 1
        else:
            bad.append((x, y))
    ok = not bad and not cover and tie <= TIE_MAX
    worst = max(max(abs(a - b) for a, b in zip(px(raw, x, y), px(other, x, y))) for x, y in diff)
    s = '%d differ (max %d/255): %d at seams%s, %d texel ties, %d other%s; coverage differs at %d' % (
        len(diff), worst, seam, '' if flat is None else ', of them %d in the seamless band' % in_band,
        tie, len(bad), (' e.g. (%d,%d) raw %s vs %s' % (
            bad[0][0], bad[0][1], tuple(px(raw, *bad[0])), tuple(px(other, *bad[0])))) if bad else '',
        len(cover))
    return ok, s


def first_divergence(raw, other, masks=None, flat=None):
    """(index or 'image' or None, description) of the first item where two runs differ."""
    if not raw.complete:
        return 'host-crash', 'the sequence does not complete on the raw host'
    if not other.complete:
        return 'crash', 'the sequence does not complete through cubeshim (crash, hang or exit)'

    for (k, op, r1), (_, _, r2) in zip(raw.ops, other.ops):
        if r1 != r2:
            return k, '%s: raw "%s", other "%s"' % (op, r1, r2)
    if len(raw.ops) != len(other.ops):
        return 'crash', 'op counts differ'
    ok, s = image_verdict(raw.image, other.image, masks, flat)
    if ok:
        return None, s
    return 'image', s


# ---------------------------------------------------------------------------------------------
# classification


def draw_format(w):
    """{attribute: components} a draw op sends per vertex (None: not a draw), as Mesa's display
    list compiler sees it: glRect is glVertex2f; arrays send what their ATTRS name."""
    if w[0] == 'Prim' and len(w) > 2:
        f = {}
        for word in w[2].split('+'):
            if len(word) >= 3 and word[1].isdigit():
                key = word[0] + (word[-1] if word[0] == 'M' else '')
                f[key] = int(word[1])
        return f
    if w[0] == 'Sphere' and len(w) > 7:
        f = {'N': 3, 'V': 3}
        f.update({'T': 3} if 'T' in w[7] else {})
        f.update({'C': 3} if 'C' in w[7] else {})
        return f
    if w[0] == 'Rect':
        return {'V': 2}
    if w[0] == 'BadInBegin':
        return {'N': 3, 'V': 3}
    if w[0] == 'Arrays' and len(w) > 4:
        names = {'V': ('V', 3), 'N': ('N', 3), 'T': ('T', 4), 'C': ('C', 4), '1': ('M1', 4)}
        if w[1] == 'Interleaved':
            return {'T': 4, 'C': 4, 'N': 3, 'V': 4}
        return dict(names[c] for c in w[4] if c in names)
    return None


def restores_current(w):
    """An array draw that ends by setting the current values its arrays left indeterminate
    (GL 1.3 2.8; dt_draw.c restore_current): all but ArrayElement."""
    return w[0] == 'Arrays' and len(w) > 1 and w[1] != 'ArrayElement'


def colours_after_colour_array(ops):
    """D8 (README): a list's ops hold an array draw with a colour array, then a draw that sends
    colours per vertex (a Prim with C, a Sphere with C)."""
    arrays = False
    for w in ops:
        fmt = draw_format(w)
        if fmt is None:
            continue
        if w[0] == 'Arrays' and 'C' in fmt:
            arrays = True
        elif arrays and 'C' in fmt:
            return True
    return False


def list_leaves_attrs(body):
    """D10: the attributes (draw_format keys but V) whose last draw in a list is followed, later
    in the list, by a compiled command that is not a draw."""
    last, cmd_at = {}, -1
    for i, w in enumerate(body):
        fmt = draw_format(w)
        if fmt is not None:
            last.update({a: i for a in fmt if a != 'V'})
        elif w[0] in ('CallList', 'CallLists'):
            return set()                  # what a nested list leaves: not followed here
        elif not w[0].startswith(('Get', 'Is')):
            cmd_at = i                    # queries are not compiled (GL 1.3 5.4)
    return {a for a, i in last.items() if i < cmd_at}


def calllists_names(w, base):
    """The list names a CallLists op calls, as strings (dt_exec.c: up to 16, ListBase added)."""
    if len(w) < 3:
        return []
    byte = w[1] != 'GL_UNSIGNED_INT'
    try:
        return [str(base + (int(x) & 0xff if byte else int(x))) for x in w[3:3 + min(int(w[2]), 16)]]
    except ValueError:
        return []


GL_CURRENT_BIT = 0x1


def attrib_mask(word):
    """PushAttrib's mask word as a number (a GL_*_BIT name, GL_ALL_ATTRIB_BITS or 0x...)."""
    names = {'GL_CURRENT_BIT': GL_CURRENT_BIT, 'GL_ALL_ATTRIB_BITS': 0xFFFFFFFF}
    if word in names:
        return names[word]
    try:
        return int(word, 0)
    except ValueError:
        return 0                          # another named group: not the current values


def pops_current(ops, stack):
    """D9 (README): do these executed ops pop a frame pushed with CURRENT_BIT?  stack holds the
    masks pushed so far (updated)."""
    hit = False
    for w in ops:
        if w[0] == 'PushAttrib' and len(w) > 1:
            stack.append(attrib_mask(w[1]))
        elif w[0] == 'PopAttrib' and stack:
            hit |= bool(stack.pop() & GL_CURRENT_BIT)
    return hit


TEXTURE_MATRIX_CHANGES = ('Rotatef', 'Scalef', 'Translatef', 'MultMatrixf', 'LoadMatrixf',
                          'LoadIdentity')


def d16_step(w, tex_mode, drawn, changed):
    """D16 (README) over one op executed outside lists: (texture matrix mode, a draw executed,
    the texture matrix changed since the last draw); changed is 'push' at a glPushMatrix or
    glPopMatrix of the texture matrix after such a change, which Mesa's next draw ignores."""
    if w[0] == 'MatrixMode' and len(w) > 1:
        return w[1] == 'GL_TEXTURE', drawn, changed
    if draw_format(w) is not None or w[0] in ('CallList', 'CallLists'):
        return tex_mode, True, False
    if tex_mode and drawn and w[0] in TEXTURE_MATRIX_CHANGES:
        return tex_mode, drawn, True
    if tex_mode and changed and w[0] in ('PushMatrix', 'PopMatrix'):
        return tex_mode, drawn, 'push'
    return tex_mode, drawn, changed


def triggers(native):
    """Op index of the first occurrence of each documented Mesa deviation in the native run."""
    t = {}
    compiling, mode, last_fmt = False, '', None
    lists, body, name = {}, [], None
    base, stale = 0, set()        # D10: the arrays of the last array draw executed
    stack = []
    tex_mode, drawn, changed = False, False, False     # D16
    for k, op, res in native.ops:
        w = op.split()
        ok = res.startswith('e=0')
        executed = not (compiling and mode == 'GL_COMPILE')
        if not compiling and ok:
            tex_mode, drawn, changed = d16_step(w, tex_mode, drawn, changed)
            if changed == 'push':
                t.setdefault('D16', k)
                changed = True
        if w[0] in ('PushAttrib', 'PopAttrib') and ok and executed and pops_current([w], stack):
            t.setdefault('D9', k)
        if w[0] == 'CallList' and len(w) > 1 and pops_current(lists.get(w[1], []), stack):
            t.setdefault('D9', k)
        if executed:
            if w[0] == 'ListBase' and len(w) > 1 and not compiling:
                base = int(w[1]) if w[1].isdigit() else base
            if w[0] == 'CallLists' and not compiling and any(
                    stale & list_leaves_attrs(lists.get(n, [])) for n in calllists_names(w, base)):
                t.setdefault('D10', k)
            fmt = draw_format(w)
            if fmt is not None or w[0] in ('CallList', 'CallLists'):
                stale = {a for a in fmt if a != 'V'} if fmt and restores_current(w) and \
                    not compiling else set()
        if compiling and w[0] != 'EndList':
            body.append(w)
        if w[0] == 'EndList' and ok and compiling and name is not None:
            lists[name] = body
        called = calllists_names(w, base) if w[0] == 'CallLists' else \
            w[1:2] if w[0] == 'CallList' else []
        if any(colours_after_colour_array(lists.get(n, [])) for n in called):
            t.setdefault('D8', k)       # glCallLists runs each list as glCallList does (5.4)
        if w[0] in ('TexImage2D', 'CopyTexImage2D') and ok:
            border = w[6] if w[0] == 'TexImage2D' else (w[8] if len(w) > 8 else '0')
            if border == '1':
                t.setdefault('D2', k)
        if w[0] == 'TexImage2D' and len(w) > 1 and w[1] == 'GL_PROXY_TEXTURE_CUBE_MAP' and compiling:
            t.setdefault('D3', k)
        if compiling and mode == 'GL_COMPILE_AND_EXECUTE':
            # D5 (README): a draw that brings a vertex attribute (or a larger size) the previous
            # draw of the list did not have makes the list's next command report
            # INVALID_OPERATION, and the host's Begin/End errors are wrong from then on; an
            # array draw's next commands are its own (dt_draw.c sets the current values it left
            # indeterminate back), and so are a BadInBegin's (its forbidden call comes after its
            # glNormal3f and glVertex3f), so the error lands on the draw's op
            fmt = draw_format(w)
            if fmt is not None:
                if last_fmt is not None and any(n > last_fmt.get(a, 0) for a, n in fmt.items()):
                    own = restores_current(w) or w[0] == 'BadInBegin'
                    t.setdefault('D5', k if own else k + 1)
                last_fmt = fmt
        if w[0] == 'NewList' and ok:
            compiling, mode, last_fmt = True, w[2] if len(w) > 2 else '', None
            body, name = [], w[1] if len(w) > 1 else None
        if w[0] == 'EndList' and ok:
            compiling = False
    for k, note in native.notes:
        if note.split()[0] in ('D1', 'D19'):
            t.setdefault(note.split()[0], k)
    return t


def item_of(seq, where):
    if where == 'image':
        return seq.image
    for k, op, res in seq.ops:
        if k == where:
            return op, res
    return None


def d4(raw_item, other_item):
    op, r1 = raw_item
    _, r2 = other_item
    return 'GL_TEXTURE_INTERNAL_FORMAT' in op and r1.endswith('v=%d' % GL_RGBA) and \
        r2.endswith('v=1')


def d6(raw_item, other_item):
    """D6 (README, found by this tester): Mesa 22.3's glGetTexLevelParameterfv computes the
    integer answer and converts it to the caller's float even when the query failed (an invalid
    level or pname), writing an uninitialised value.  OpenGL 1.3, 2.5: "the command generating
    the error is ignored so that it has no effect on GL state or framebuffer contents" -- nor on
    the caller's memory.  The raw host reports the error and a value; the other side the same
    error and nothing written."""
    op, r1 = raw_item
    _, r2 = other_item
    if op.split()[0] != 'GetTexLevelParameterfv':
        return False
    e1, _, v1 = r1.partition(' v=')
    e2, _, v2 = r2.partition(' v=')
    return e1 == e2 and e1 != 'e=0' and v1 != '' and v2 == ''


def d7(native, where, raw_item, other_item):
    """D7 (README, found by this tester): a GetTexImage of a face level >= 1 that the native
    run's notes (dt_judge.c) mark as possibly lost by Mesa 22.3 when a level-0 image that does
    not fit it was specified on the object (OpenGL 1.3, 3.8.1: a TexImage2D defines "the image
    indicated by level" of its target, no other); both sides return the same size, without
    error, with other bytes."""
    op, r1 = raw_item
    _, r2 = other_item
    if op.split()[0] != 'GetTexImage' or (where, 'D7') not in native.notes:
        return False
    b1, b2 = r1.split(' hash=')[0], r2.split(' hash=')[0]
    return b1 == b2 and b1.startswith('e=0 bytes=')


def d11(seq, where):
    """D11 (README, found by this tester): a query of a current value (GL_CURRENT_...) while a
    list is compiled with COMPILE_AND_EXECUTE, after a draw compiled into it: "commands are
    executed as they are compiled" (GL 1.3 5.4), so the value is the draw's last one; Mesa
    draws the list's primitives late and reports the value from before them."""
    compiling, mode, drew = False, '', False
    for k, op, res in seq.ops:
        w = op.split()
        if k == where:
            return (compiling and mode == 'GL_COMPILE_AND_EXECUTE' and drew and
                    w[0] in ('GetFloatv', 'GetIntegerv', 'GetDoublev', 'GetBooleanv') and
                    len(w) > 1 and w[1].startswith('GL_CURRENT_'))
        ok = res.startswith('e=0')
        if w[0] == 'NewList' and ok:
            compiling, mode, drew = True, w[2] if len(w) > 2 else '', False
        elif w[0] == 'EndList' and ok:
            compiling = False
        elif compiling and draw_format(w) is not None:
            drew = True
    return False


CUBE_FACES = {'GL_TEXTURE_CUBE_MAP_%s_%s' % (s, a) for s in ('POSITIVE', 'NEGATIVE')
              for a in 'XYZ'}


def bgra_faces(seq):
    """D13's trigger: a TexImage2D of a cube face from GL_BGRA data that succeeded."""
    for k, op, res in seq.ops:
        w = op.split()
        if (w[0] == 'TexImage2D' and len(w) > 7 and w[1] in CUBE_FACES and w[7] == 'GL_BGRA'
                and res.startswith('e=0')):
            return True
    return False


def d13_candidate(judged, raw):
    """An image divergence native shares with the raw host, in a sequence with D13's trigger:
    to be run again on the raw host with --bgra-as-rgba (Judge.d13)."""
    cls, where, _ = judged
    return cls == 'backend' and where == 'image' and bgra_faces(raw)


# D12's probe: glIsEnabled(GL_DITHER), which is enabled in a new context and which no generated
# op changes (dt_enums.c has no name for it).  Mesa answers GL_FALSE inside a glBegin.
D12_PROBE = 'IsEnabled 0x0BD0'


def d12_probe_text(seq):
    """The sequence's ops with D12_PROBE before the first and after each (Judge.d12)."""
    lines = [D12_PROBE]
    for _, op, _ in seq.ops:
        lines += [op, D12_PROBE]
    return '\n'.join(lines) + '\n'


def d12_stuck(probed):
    """From the raw host's run of d12_probe_text: {op index k: True} for each op after which
    Mesa was inside a glBegin of its own that a glCallList or glCallLists began (the probe
    answered GL_FALSE, where the first probe answered GL_TRUE, and the op where it began is a
    call).  None when the run does not show it (it crashed, or the first probe failed)."""
    res = [r for _, _, r in probed.ops]
    if not probed.complete or len(res) % 2 == 0 or not res[0].endswith('v=1'):
        return None
    stuck, inside, by_call = {}, False, False
    for k in range(len(res) // 2):
        op = probed.ops[2 * k + 1][1].split()
        now = res[2 * k + 2].endswith('v=0')
        if now and not inside:
            by_call = op[0] in ('CallList', 'CallLists')
        inside = now
        if now and by_call:
            stuck[k] = True
    return stuck


def d12(stuck, where):
    """D12 (README, found by this tester): Mesa left inside a glBegin of its own by a glCallList
    or glCallLists, measured on the raw host (d12_stuck).  The item is the call, or comes while
    the state lasts, or is the command that ends it; the image after any such call.  GL 1.3
    5.4: a list's commands are executed as if given there, and none of them is a Begin; there
    Mesa's glGetError answers 0 (2.6.3: it is not allowed inside), so the errors of the list's
    commands and of the program's next ones are lost, its glIsEnabled answers GL_FALSE, and its
    draws are refused."""
    if not stuck:
        return False
    if where == 'image':
        return True
    return stuck.get(where, False) or stuck.get(where - 1, False)


# Ops that are one GL command each (dt_exec.c), for D14: removing one the host refused changes
# nothing the spec lets that command change.
SINGLE_COMMAND_OPS = {
    'BindTexture', 'TexImage1D', 'TexImage2D', 'TexImage3D', 'TexSubImage2D', 'CopyTexImage2D',
    'CopyTexSubImage2D', 'TexParameteri', 'TexParameterf', 'TexParameterfv', 'TexGeni', 'TexGenf',
    'TexGend', 'TexGeniv', 'TexGenfv', 'TexGendv', 'TexGenPlane', 'Enable', 'Disable', 'TexEnvi',
    'TexEnvfv', 'ActiveTexture', 'ClientActiveTexture', 'PushAttrib', 'PopAttrib', 'MatrixMode',
    'PushMatrix', 'PopMatrix', 'LoadMatrixf', 'MultMatrixf', 'ListBase',
}


def without_refused(seq):
    """D14: the sequence's op lines without the single-command ops the host refused (their
    result an error) outside list compilation; None when there is none."""
    lines, dropped, compiling = [], False, False
    for _, op, res in seq.ops:
        w = op.split()
        refused = res.startswith('e=') and not res.startswith('e=0')
        if w[0] == 'NewList' and res.startswith('e=0'):
            compiling = True
        elif w[0] == 'EndList' and res.startswith('e=0'):
            compiling = False
        if refused and not compiling and w[0] in SINGLE_COMMAND_OPS:
            dropped = True
            continue
        lines.append(op)
    return '\n'.join(lines) + '\n' if dropped else None


# (op words compared lower case: an enum named or in hex)
GEN_ENABLES = {'S': ('gl_texture_gen_s', '0x0c60'), 'T': ('gl_texture_gen_t', '0x0c61'),
               'R': ('gl_texture_gen_r', '0x0c62'), 'Q': ('gl_texture_gen_q', '0x0c63')}
CUBE_GEN_MODES = ('gl_reflection_map', 'gl_normal_map', '0x8512', '0x8511')


def without_unused_cube_texgen_modes(seq):
    """D25: the sequence's op lines without the TexGen ops that set GL_TEXTURE_GEN_MODE to a
    cube-map mode (REFLECTION_MAP, NORMAL_MAP) for a coordinate whose generation the sequence
    never enables (no Enable of its GL_TEXTURE_GEN_x on any unit, in a list or not, and for q
    no EnableGenQ): GL 1.3 2.10.4 generates a coordinate only where its generation is enabled,
    so such a mode draws nothing, and the sequence without it draws the same.  None when
    there is none to leave out."""
    ops = [op for _, op, _ in seq.ops]
    enabled = set()
    for op in ops:
        w = op.split()
        if w and w[0] == 'EnableGenQ':
            enabled.add('Q')
        elif len(w) > 1 and w[0] == 'Enable':
            enabled |= {c for c, names in GEN_ENABLES.items() if w[1].lower() in names}
    lines, dropped = [], False
    for op in ops:
        w = op.split()
        coord = w[1][3:] if len(w) > 3 and w[1].startswith('GL_') else None
        if (w and w[0].startswith('TexGen') and w[0] != 'TexGenPlane' and len(w) > 3 and
                w[2] == 'GL_TEXTURE_GEN_MODE' and w[3].lower() in CUBE_GEN_MODES and
                coord in GEN_ENABLES and coord not in enabled):
            dropped = True
            continue
        lines.append(op)
    return '\n'.join(lines) + '\n' if dropped else None


COPY_OPS = ('CopyTexImage2D', 'CopyTexSubImage2D')
FACE_OPS = ('TexImage2D', 'TexSubImage2D') + COPY_OPS
# ops after which a later GetTexImage may read another cube map, when they succeed (a list
# call: when a list it calls holds one, copy_before)
REBINDING_OPS = ('DeleteTextures', 'ActiveTexture', 'PopAttrib')


def region_differs(a, b, copy_op):
    """Whether two frames differ in any byte of the region a CopyTexImage2D (x y w h after
    target, level, internal format) or CopyTexSubImage2D (after target, level, xoffset,
    yoffset) reads."""
    w = copy_op.split()
    at = 4 if w[0] == 'CopyTexImage2D' else 5
    try:
        x, y, cw, ch = (int(v) for v in w[at:at + 4])
    except ValueError:
        return True
    if a is None or b is None:
        return True
    return any(px(a, u, v) != px(b, u, v) for v in range(max(y, 0), min(y + ch, 32))
               for u in range(max(x, 0), min(x + cw, 32)))


def copy_before(seq, where):
    """For a GetTexImage at `where`: the index of the framebuffer copy (executed, not compiled)
    that last wrote the image it reads, with nothing after it that could have rebound or
    changed that image; None otherwise.  A COMPILE_AND_EXECUTE list's commands are executed as
    they are compiled (GL 1.3 5.4), and a list call executes the commands of the lists it calls
    (their results unknown: what could write the face or rebind counts as if it did)."""
    item = item_of(seq, where)
    if item is None or item[0].split()[0] != 'GetTexImage':
        return None
    face = item[0].split()[1:3]
    st = {'last': None, 'bound': None, 'at_copy': None, 'base': 0, 'steps': 0}
    lists, compiling, body, name = {}, None, [], None

    def bind(to):
        st['bound'] = to              # the same cube bound again keeps the copied image
        if st['at_copy'] is None or to != st['at_copy']:
            st['last'] = None

    def called(w, depth):
        """The commands of the lists a call executes (GL 1.3 5.4), followed as far as they can
        rebind or write the face; False when there are too many to follow."""
        names = calllists_names(w, st['base']) if w[0] == 'CallLists' else w[1:2]
        for n in names if depth < MAX_LIST_NESTING else []:
            for v in lists.get(n, []):
                st['steps'] += 1
                if st['steps'] > INLINE_MAX:
                    return False
                if v[0] == 'ListBase' and len(v) > 1 and v[1].isdigit():
                    st['base'] = int(v[1])
                elif v[0] in ('CallList', 'CallLists'):
                    if not called(v, depth + 1):
                        return False
                elif v[0] in FACE_OPS and v[1:3] == face:
                    st['last'] = None
                elif v[:2] == ['BindTexture', 'GL_TEXTURE_CUBE_MAP'] and len(v) > 2:
                    bind(v[2])
                elif v[0] in REBINDING_OPS:
                    st['last'], st['bound'] = None, None
        return True

    for k, op, res in seq.ops:
        if k == where:
            return st['last']
        w = op.split()
        if w[0] == 'NewList' and res.startswith('e=0') and len(w) > 2:
            compiling, body, name = w[2], [], w[1]
            continue
        if w[0] == 'EndList' and res.startswith('e=0') and compiling:
            lists[name], compiling = body, None
            continue
        if compiling and compiled(w) and w[0] != 'NewList':
            body.append(w)
        if compiling == 'GL_COMPILE':
            continue
        if compiling and res.startswith('e=INVALID_OPERATION') and (
                w[0] in FACE_OPS + REBINDING_OPS + ('BindTexture',)):
            st['last'], st['bound'] = None, None    # D5: Mesa's own error, the effect unknown
            continue
        if not res.startswith('e=0'):
            continue
        if w[0] == 'ListBase' and len(w) > 1 and w[1].isdigit():
            st['base'] = int(w[1])
        elif w[0] == 'DeleteLists' and len(w) > 2 and w[1].isdigit() and w[2].isdigit():
            for n in [n for n in lists if int(w[1]) <= int(n) < int(w[1]) + int(w[2])]:
                del lists[n]
        elif w[0] in ('CallList', 'CallLists'):
            if not called(w, 0):
                st['last'], st['bound'] = None, None
        elif w[0] in FACE_OPS and w[1:3] == face:
            st['last'], st['at_copy'] = (k, st['bound']) if w[0] in COPY_OPS else (None, None)
        elif w[:2] == ['BindTexture', 'GL_TEXTURE_CUBE_MAP'] and len(w) > 2:
            bind(w[2])
        elif w[0] in REBINDING_OPS:
            st['last'], st['bound'] = None, None
    return None


# ops that are not compiled into a display list (GL 1.3 5.4: they are executed immediately)
NOT_COMPILED = ('GetError', 'GenLists', 'DeleteLists', 'IsList', 'GenTextures', 'DeleteTextures',
                'IsTexture', 'IsEnabled', 'ClientActiveTexture', 'Flush')


def compiled(w):
    return not (w[0] in NOT_COMPILED or w[0].startswith('Get'))


# GL 1.3 5.4: "an implementation-dependent limit on the number of nested display lists"; Mesa's
# GL_MAX_LIST_NESTING (what --check-profile reads, dt_profile.c).  A list may call itself: it runs
# to that depth.  INLINE_MAX bounds the commands run (a list that calls itself twice doubles them
# per level).
MAX_LIST_NESTING = 64
INLINE_MAX = 20000


def inline_lists(seq, direct=False, wrap=False):
    """D15: the sequence's op lines with every list call executed outside list compilation
    replaced by the commands of the lists it calls, as they were compiled (GL 1.3 5.4: "the
    commands in the display list are executed in order, as if they were issued"), nested
    calls (to the nesting limit) and ListBase included.  With `direct` (lists_direct) a GL_COMPILE_AND_EXECUTE list's
    commands are also given directly, its calls inlined, and the list then compiled with
    GL_COMPILE from its compiled commands (5.4: they "are executed as they are compiled").
    With `wrap` (D24, lists_wrapped) each draw that a called list runs is compiled alone into a
    list of its own (WRAP_BASE + k) and called at once.
    None when there is nothing to change or it would run more than INLINE_MAX commands.  A
    NewList inside a list is an error (5.4) and no command of it: it is left out."""
    lists, out, state = {}, [], {'base': 0, 'inlined': False, 'steps': 0, 'wrapped': 0}
    compiling, body, name, shown = False, [], None, []

    def run(w, depth, seen):
        state['steps'] += 1
        if state['steps'] > INLINE_MAX:
            return False
        if w[0] == 'ListBase' and len(w) > 1 and w[1].isdigit():
            state['base'] = int(w[1])
        if w[0] not in ('CallList', 'CallLists'):
            if wrap and depth > 0 and (block_op(w) or w[0] == 'Arrays'):
                state['wrapped'] += 1
                name = WRAP_BASE + state['wrapped']
                out.extend(['NewList %d GL_COMPILE' % name, ' '.join(w), 'EndList',
                            'CallList %d' % name])
            else:
                out.append(' '.join(w))
            return True
        names = calllists_names(w, state['base']) if w[0] == 'CallLists' else w[1:2]
        state['inlined'] = True
        if depth >= MAX_LIST_NESTING:
            return True                 # GL 1.3 5.4: beyond the nesting limit a call does nothing
        for n in names:
            for v in lists.get(n, []):
                if not run(v, depth + 1, seen + (n,)):
                    return False
        return True

    def executed(shown, ended):
        """A COMPILE_AND_EXECUTE list's commands given directly, then its definition."""
        state['inlined'] = True
        for w in shown:
            if not run(w, 0, ()):
                return False
        out.append('NewList %s GL_COMPILE' % name)
        out.extend(' '.join(w) for w in body)
        out.extend(['EndList'] if ended else [])
        return True

    for _, op, res in seq.ops:
        w = op.split()
        ok = res.startswith('e=0')
        if compiling:
            if w[0] == 'EndList' and ok:
                compiling = False
                if shown is not None and not executed(shown, True):
                    return None
                lists[name] = body
                out.extend([] if shown is not None else [op])
                continue
            if compiled(w) and w[0] != 'NewList':   # 5.4: NewList while compiling is an
                body.append(w)                        # error, compiled into nothing
            if shown is not None:
                shown.extend([w] if w[0] != 'NewList' else [])
            else:
                out.append(op)              # the list is defined as before
            continue
        if w[0] == 'NewList' and ok and len(w) > 2:
            compiling, body, name = True, [], w[1]
            shown = [] if direct and w[2] == 'GL_COMPILE_AND_EXECUTE' else None
            out.extend([] if shown is not None else [op])
            continue
        if not run(w, 0, ()):
            return None
    if compiling and shown is not None and not executed(shown, False):
        return None                         # a list left open (the executor ends it)
    return '\n'.join(out) + '\n' if state['inlined'] else None


def lists_direct(seq):
    """The sequence with every command a display list executes given directly (inline_lists
    with COMPILE_AND_EXECUTE lists too): native corrects a documented deviation only in what it
    sees, and it passes lists through (Judge.native_direct)."""
    return inline_lists(seq, direct=True)


# D24: the names of the one-draw lists of lists_wrapped (the generator names lists below 100)
WRAP_BASE = 1000000


def lists_wrapped(seq):
    """D24: lists_direct with each draw a called list runs compiled alone into a list of its
    own and called at once (GL 1.3 5.4: a list's commands "are executed in order, as if they
    were issued"): the host then draws every such draw as it draws a list's (Mesa triangulates
    a list's quads and quad strips as it does those of glDrawElements, not as glBegin's), and
    nothing a list's draw leaves behind in Mesa's list execution reaches the next command."""
    return inline_lists(seq, direct=True, wrap=True)


# D24: what an Arrays op sets back after its draw (dt_draw.c, save_current and restore_current)
# is read when the op runs; compiled into a list, that is while the list is compiled, so a later
# call sets those values, and the op given directly would set the values current then.  The
# pinned form follows each such op in its list with the values it compiled (Color4f, Normal3f,
# TexCoord4f, MultiTexCoord4f1; the same values again: the same program), read by PIN_QUERIES
# in a probe run (GL 1.3 6.1: queries change no state, and are not compiled, 5.4).
PIN_QUERIES = ('GetFloatv GL_CURRENT_COLOR', 'GetFloatv GL_CURRENT_NORMAL',
               'GetIntegerv GL_ACTIVE_TEXTURE', 'GetFloatv GL_CURRENT_TEXTURE_COORDS')
PIN_START_DIR = ['0.31', '-0.47', '0.83', '1']      # save_current's other unit while compiling
GL_TEXTURE0, GL_TEXTURE1 = 0x84C0, 0x84C1


def restored_attrs(w):
    """The current values an Arrays op sets back after its draw (restore_current): C colour, N
    normal, T unit 0's texture coordinates, 1 unit 1's; '' when none (ArrayElement sets them)."""
    if w[0] != 'Arrays' or len(w) < 5 or w[1] == 'ArrayElement':
        return ''
    return 'CNT' if w[1] == 'Interleaved' else ''.join(c for c in w[4] if c in 'CNT1')


def compiled_arrays(seq):
    """Indices into seq.ops of the Arrays ops compiled into a display list that set a value back."""
    out, compiling = [], False
    for j, (_, op, res) in enumerate(seq.ops):
        w = op.split()
        if compiling:
            if w[0] == 'EndList' and res.startswith('e=0'):
                compiling = False
            elif restored_attrs(w):
                out.append(j)
        elif w[0] == 'NewList' and res.startswith('e=0') and len(w) > 2:
            compiling = True
    return out


def pin_probe_text(seq, at):
    """The op lines with PIN_QUERIES before each op of `at` (compiled_arrays)."""
    lines = []
    for j, (_, op, _) in enumerate(seq.ops):
        lines += list(PIN_QUERIES) if j in at else []
        lines.append(op)
    return '\n'.join(lines) + '\n'


def pinned_seq(seq, at, probe):
    """seq with each op of `at` followed by the values it compiled, from the probe run of
    pin_probe_text (None when a query there failed or the probe did not complete)."""
    if not probe.complete:
        return None
    got = [res for _, _, res in probe.ops]
    pinned, p = Seq(seq.seed), 0
    for j, (k, op, res) in enumerate(seq.ops):
        if j not in at:
            pinned.ops.append((k, op, res))
            p += 1
            continue
        vals = []
        for q in got[p:p + len(PIN_QUERIES)]:
            if not q.startswith('e=0 v='):
                return None
            vals.append(q[len('e=0 v='):].split(','))
        p += len(PIN_QUERIES) + 1
        pinned.ops.append((k, op, res))
        attrs, active = restored_attrs(op.split()), int(vals[2][0])
        tc = lambda unit: vals[3][:4] if active == unit else PIN_START_DIR  # noqa: E731
        for a, name, v in (('C', 'Color4f', vals[0][:4]), ('N', 'Normal3f', vals[1][:3]),
                           ('T', 'TexCoord4f', tc(GL_TEXTURE0)),
                           ('1', 'MultiTexCoord4f1', tc(GL_TEXTURE1))):
            if a in attrs:
                pinned.ops.append((k, ' '.join([name] + v), 'e=0'))
    pinned.image, pinned.complete = seq.image, seq.complete
    return pinned


# ops that end with glEnd or are a glRect (dt_draw.c): the blocks llvmpipe merges (D17)
BLOCK_OPS = ('Prim', 'Sphere', 'Rect', 'BadInBegin')


def block_op(w):
    return w[0] in BLOCK_OPS or w[:2] == ['Arrays', 'ArrayElement']


def with_flushes(seq):
    """D17: the sequence's op lines, to be run again with --flush-ends (a glFlush after every
    glEnd and glRect, dt_draw.c), when it has two or more blocks; None otherwise.  GL 1.3 5.5:
    Flush changes no state and no pixel; Appendix A, rule 1: the same command on the same GL
    state gives the same result."""
    if sum(block_op(op.split()) for _, op, _ in seq.ops) < 2:
        return None
    return '\n'.join(op for _, op, _ in seq.ops) + '\n'


def with_unit_reselected(seq):
    """D18: the sequence's op lines, to be run again with --reselect-unit (before every draw
    outside lists, glActiveTexture(GL_TEXTURE0) and back to the active unit), when it selects a
    unit or the texture matrix; None otherwise.  GL 1.3 2.7: the pair leaves the selector, and
    every other state, as it was."""
    if not any(op.startswith('ActiveTexture') or op.startswith('MatrixMode GL_TEXTURE')
               for _, op, _ in seq.ops):
        return None
    return '\n'.join(op for _, op, _ in seq.ops) + '\n'


# D20: the current values, queried (GL 1.3 6.1: a query changes no state)
CURRENT_QUERIES = ('GetFloatv GL_CURRENT_COLOR', 'GetFloatv GL_CURRENT_NORMAL',
                   'GetFloatv GL_CURRENT_TEXTURE_COORDS')


def with_current_queried(seq):
    """D20: the sequence's op lines with the current colour, normal and texture coordinates
    queried right before every PopAttrib executed outside list compilation; None without one.
    GL 1.3 6.1: a query returns state and changes none, so the two host runs must draw the
    same; Mesa's PopAttrib, without a query before it, keeps a colour set inside the frame after
    a state command (Mesa findings)."""
    out, compiling, changed = [], False, False
    for _, op, res in seq.ops:
        w = op.split()
        ok = res.startswith('e=0')
        if w[0] == 'PopAttrib' and not compiling:
            out.extend(CURRENT_QUERIES)
            changed = True
        out.append(op)
        if w[0] == 'NewList' and ok:
            compiling = True
        elif w[0] == 'EndList' and ok:
            compiling = False
    return '\n'.join(out) + '\n' if changed else None


def with_incomplete_untextured(seq, notes):
    """D21: the sequence's op lines with "Untextured u" before and "Retextured u" after each op
    k for which the native run's notes (--incomplete-notes) hold `INC unit=u`: a draw, outside
    list compilation, with unit u's enabled cube map not cube complete.  EXT_texture_cube_map
    and GL 1.3 3.8.10: it is then "as if texture mapping were disabled" for the unit, which the
    pair does for that draw (dt_exec.c).  Not inside a list being compiled, where the pair's
    glDisable/glEnable would be compiled too (Judge.d21 gives the lists' commands directly
    first).  None without such a note."""
    at = {}
    for k, note in notes:
        w = note.split()
        if w[0] == 'INC' and len(w) > 1 and w[1].startswith('unit='):
            at.setdefault(k, []).append(w[1][5:])
    out, compiling, changed = [], False, False
    for k, op, res in seq.ops:
        here = [] if compiling else at.get(k, [])
        out.extend('Untextured ' + u for u in here)
        out.append(op)
        out.extend('Retextured ' + u for u in here)
        changed |= bool(here)
        w = op.split()
        if w[0] in ('NewList', 'EndList') and res.startswith('e=0'):
            compiling = w[0] == 'NewList'
    return '\n'.join(out) + '\n' if changed else None


# D22: the twelve 1e-5 radian rotations (--tex-jitter) of the texture matrices (x+ ... z-) or of
# the modelview matrix (mx+ ... mz-), and how many pixels a run with one of them may change on
# the raw host and still count as the same picture up to GL's precision (GL 1.3 2.1.1); D22
# takes divergences of at most JITTER_MAX pixels
JITTER_AXES = ('x+', 'x-', 'y+', 'y-', 'z+', 'z-', 'mx+', 'mx-', 'my+', 'my-', 'mz+', 'mz-')
JITTER_MAX = 8


def differing(a, b):
    return [(x, y) for y in range(32) for x in range(32) if not near(px(a, x, y), px(b, x, y), TOL)]


def off_seams(pixels, masks):
    """The pixels not at a face seam of either mask (masks = (raw, backend) or None: all)."""
    if masks is None:
        return list(pixels)
    return [(x, y) for x, y in pixels if not seam_at(masks[0], x, y) and not seam_at(masks[1], x, y)]


def jitter_composite(raw, other, jittered, masks=None):
    """D22: the raw host's image with each pixel that differs from the backend's replaced by the
    backend's where one of the jittered raw runs draws it within 1/255 as the backend does; a
    jittered run that changes more than JITTER_MAX pixels of the raw host's picture away from the
    face seams of `masks` (where the image rule accepts either side anyway) is no precision
    perturbation and counts for nothing.  None when no pixel is replaced."""
    runs = [j for j in jittered if j is not None and len(j) == len(raw) and
            len(off_seams(differing(raw, j), masks)) <= JITTER_MAX]
    img, changed = bytearray(raw), False
    for x, y in differing(raw, other):
        if any(near(px(j, x, y), px(other, x, y), TOL) for j in runs):
            o = 4 * (y * 32 + x)
            img[o:o + 4] = other[o:o + 4]
            changed = True
    return bytes(img) if changed else None


def classify(where, raw, other, native, masks=None, b_is_native=False, flat=None):
    """'ok', 'host-deviation:Dn', 'backend', 'layer', 'three-way', 'native' or 'crash'.
    masks = (raw, other, native) mask images, for an image item, flat the raw host's image
    without seamless filtering (image_verdict).  When B is the native backend
    itself, its run is the third opinion too: a divergence no deviation explains is 'native'."""
    if where is None:
        return 'ok'
    if where in ('crash', 'host-crash'):
        return where
    if not native.complete:
        return 'three-way'
    n_item, o_item, r_item = item_of(native, where), item_of(other, where), item_of(raw, where)
    if where == 'image':
        mr, mo, mn = masks if masks else (None, None, None)
        have = mr is not None and mo is not None and mn is not None
        n_eq_o = have and image_verdict(native.image, other.image, (mn, mo), flat)[0] is True
        n_eq_r = have and image_verdict(raw.image, native.image, (mr, mn), flat)[0] is True
    else:
        n_eq_o, n_eq_r = n_item == o_item, n_item == r_item
    if where != 'image' and d4(r_item, o_item) and (n_eq_o or b_is_native):
        return 'host-deviation:D4'
    if where != 'image' and d6(r_item, o_item) and (n_eq_o or b_is_native):
        return 'host-deviation:D6'
    if where != 'image' and d7(native, where, r_item, o_item) and (n_eq_r or b_is_native):
        return 'host-deviation:D7'       # native passes Mesa's lost texels through
    if where != 'image' and d11(raw, where) and (n_eq_r or b_is_native):
        return 'host-deviation:D11'      # native passes Mesa's late list draws through
    found = triggers(native)
    at = len(raw.ops) if where == 'image' else where
    if found.get('D5', at + 1) <= at:
        return 'host-deviation:D5'       # the host's error is the deviation, whatever native says
    explained = [name for name, k in sorted(found.items(), key=lambda kv: kv[1])
                 if k <= at and name != 'D5']    # the trigger op may itself be the item
    if b_is_native:
        return 'host-deviation:' + explained[0] if explained else 'native'
    if n_eq_r:
        return 'backend'
    if not n_eq_o:
        return 'three-way'
    return 'host-deviation:' + explained[0] if explained else 'layer'


# ---------------------------------------------------------------------------------------------
# judging one sequence end to end (re-running with masks and native when needed)


def convex_hull(pts):
    """The convex hull of window points, counter-clockwise (monotone chain); collinear points
    left out."""
    pts = sorted(set(pts))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def in_hull(hull, x, y):
    """Whether (x, y) lies in the counter-clockwise convex polygon `hull` or on its edge."""
    if len(hull) < 3:
        return False
    for k in range(len(hull)):
        (ax, ay), (bx, by) = hull[k], hull[(k + 1) % len(hull)]
        if (bx - ax) * (y - ay) - (by - ay) * (x - ax) < -1e-9:
            return False
    return True


def hull_polygons(seq):
    """The convex hulls of the quads and polygons a run with --hulls drew non-convex in the
    window (its `N k HULL x0 y0 ...` notes)."""
    out = []
    for _, text in seq.notes:
        w = text.split()
        if len(w) >= 9 and w[0] == 'HULL':
            v = [float(t) for t in w[1:]]
            out.append(convex_hull(list(zip(v[0::2], v[1::2]))))
    return out


def without_hulls(raw, other, hulls):
    """`other` (an RGBA image, rows bottom first) with each pixel whose centre lies in one of
    the hulls taken from `raw`."""
    o = bytearray(other)
    for y in range(32):
        for x in range(32):
            if any(in_hull(h, x + 0.5, y + 0.5) for h in hulls):
                o[4 * (32 * y + x):4 * (32 * y + x) + 4] = raw[4 * (32 * y + x):4 * (32 * y + x) + 4]
    return bytes(o)


class Judge:
    """Judges pairs of runs, re-running what the rules need (seam masks, the native backend)
    once per batch: sources are all seeds (re-run with --seeds) or all op texts (--replay)."""

    def __init__(self, runner, backend):
        self.r, self.backend = runner, backend
        self.pool = ThreadPoolExecutor(max_workers=2)

    def aux(self, side, sources, extra):
        if not sources:
            return []
        if sources[0][0] == 'seed':
            got = self.r.run(side, ['--seeds', ','.join(str(x[1]) for x in sources)] + extra)[0]
            return [got.get(x[1], Seq(x[1])) for x in sources]
        texts = ['# seed: %d\n%s' % (i, x[1]) for i, x in enumerate(sources)]
        got = self.r.replay(side, texts, extra)[0]
        return [got.get(i, Seq(i)) for i in range(len(sources))]

    def both(self, a, b):
        """Two re-runs side by side (the machine has two cores); a, b = (side, sources, extra)."""
        fa = self.pool.submit(self.aux, *a)
        got_b = self.aux(*b)
        return fa.result(), got_b

    def judge_many(self, raws, others, sources):
        """[(class, where, description)] for each pair."""
        n = len(raws)
        first = [first_divergence(raws[i], others[i]) for i in range(n)]
        img = [i for i in range(n) if first[i][0] == 'image']
        masks, flats = {}, {}
        if img:
            src = [sources[i] for i in img]
            seamless = [i for i in img if enables_seamless(raws[i])]
            ff = self.pool.submit(self.aux, 'raw', [sources[i] for i in seamless],
                                  ['--no-seamless'])
            mr, mo = self.both(('raw', src, ['--mask']), (self.backend, src, ['--mask']))
            for j, i in enumerate(img):
                masks[i] = (mr[j].image, mo[j].image)
            for j, i in enumerate(seamless):
                flats[i] = ff.result()[j].image
            for i in img:
                if masks[i][0] is None or masks[i][1] is None:
                    first[i] = ('crash', 'a mask run did not complete')
                else:
                    first[i] = first_divergence(raws[i], others[i], masks[i], flats.get(i))
        out = [None] * n
        need = []
        for i in range(n):
            where, desc = first[i]
            if where is None:
                out[i] = ('ok', None, desc)
            elif where in ('crash', 'host-crash'):
                out[i] = (where, where, desc)
            else:
                need.append(i)
        nimg = [i for i in need if first[i][0] == 'image']
        natives, nmasks = self.both(('native', [sources[i] for i in need], ['--notes']),
                                    ('native', [sources[i] for i in nimg], ['--mask']))
        nmask = dict(zip(nimg, nmasks))
        for j, i in enumerate(need):
            where, desc = first[i]
            m = masks[i] + (nmask[i].image,) if i in nmask else None
            out[i] = (classify(where, raws[i], others[i], natives[j], m,
                               self.backend == 'native', flats.get(i)), where, desc)
        self.native_direct(out, raws, others, masks, flats)
        self.d13(out, raws, others, masks, sources)
        self.d14(out, raws, others, masks)
        self.d15(out, raws, others, masks)
        self.d17(out, raws, others, masks)
        self.d18(out, raws, others, masks)
        self.d20(out, raws, others, masks)
        self.d23(out, raws, others, masks)     # before D21, whose re-run gives the lists directly too
        self.d21(out, raws, others, masks)
        self.d22(out, raws, others, masks)
        self.d24(out, raws, others, masks)
        self.d25(out, raws, others, masks)
        self.d26(out, raws, others, masks)
        self.d27(out, raws, others, masks)
        self.d12(out, raws)
        self.copied(out, raws)
        return out

    def copied(self, out, raws):
        """A GetTexImage divergence of an image copied from the framebuffer (copy_before): the
        frame at the copy is judged by the image rule (the sequence up to the copy, run again
        on both sides).  Where the copied region of that frame differs, and the rule excuses
        every difference (within 1/255, face seams, texel ties) or a host-deviation rule
        explains it, the copied texels carry just those differences (GetTexImage's hash
        compares them exactly), and the verdict is the frame's."""
        cand = [(i, copy_before(raws[i], out[i][1])) for i in range(len(out))
                if out[i][0] in ('backend', 'layer', 'three-way') and isinstance(out[i][1], int)]
        cand = [(i, c) for i, c in cand if c is not None]
        if not cand:
            return
        texts = ['\n'.join(op for k, op, _ in raws[i].ops if k < c) + '\n' for i, c in cand]
        src = [('text', t) for t in texts]
        r, o = self.both(('raw', src, []), (self.backend, src, []))
        frames = self.judge_many(r, o, src)
        for j, ((i, c), (cls, _, desc)) in enumerate(zip(cand, frames)):
            if not region_differs(r[j].image, o[j].image, item_of(raws[i], c)[0]):
                continue                      # the same pixels copied: the copy itself differs
            if cls == 'ok' or cls.startswith('host-deviation'):
                out[i] = (cls, out[i][1], 'the image copied at op %d from a frame that %s: %s' % (
                    c, 'the image rule excuses' if cls == 'ok' else 'rule %s explains' % cls[15:],
                    desc))

    def native_direct(self, out, raws, others, masks, flats):
        """An image divergence of a sequence with display lists is classified again with the
        native run taken on the sequence with the lists' commands given directly (lists_direct;
        GL 1.3 5.4: the same program).  Native corrects a documented deviation (an incomplete
        cube beside a 2D texture, a bordered face) only where it sees the draw; in a list it
        passes through, part of the picture stays Mesa's and the verdict was three-way."""
        if self.backend == 'native':
            return
        cand = [i for i in range(len(out)) if out[i][0] in ('backend', 'layer', 'three-way')
                and out[i][1] == 'image' and i in masks]
        texts = [(i, lists_direct(raws[i])) for i in cand]
        texts = [(i, t) for i, t in texts if t is not None]
        if not texts:
            return
        src = [('text', t) for _, t in texts]
        nat, nmask = self.both(('native', src, ['--notes']), ('native', src, ['--mask']))
        for j, (i, _) in enumerate(texts):
            if nat[j].image is None or nmask[j].image is None:
                continue
            cls = classify('image', raws[i], others[i], nat[j], masks[i] + (nmask[j].image,),
                           False, flats.get(i))
            if cls.startswith('host-deviation'):
                out[i] = (cls, out[i][1], out[i][2] + ' (native given the lists\' commands directly)')

    def d15(self, out, raws, others, masks):
        """D15 (README): where the raw host, given the commands of each list it calls in place
        of the call (inline_lists), draws another picture, and that picture is what the backend
        drew (the image rule, with that run's own mask), the difference is Mesa's execution of
        display lists: GL 1.3 5.4 executes a called list's commands as if they were issued."""
        self.respecified(out, raws, others, masks, inline_lists, 'D15',
                         ('backend', 'layer', 'three-way'))

    def d17(self, out, raws, others, masks):
        """D17 (README): where the raw host, run again with a glFlush after every glEnd and
        glRect (with_flushes, --flush-ends), draws another picture, and that picture is what the
        backend drew (the image rule, with that run's own mask), the difference is llvmpipe
        merging consecutive blocks into one draw: GL 1.3 5.5 and Appendix A rule 1 make a
        block's picture independent of whether the block before it was flushed."""
        self.respecified(out, raws, others, masks, with_flushes, 'D17',
                         ('backend', 'layer', 'three-way'), ['--flush-ends'])

    def d18(self, out, raws, others, masks):
        """D18 (README): where the raw host, run again with the active texture unit selected
        away and back before every draw (with_unit_reselected, --reselect-unit), draws another
        picture, and that picture is what the backend drew, the difference is Mesa drawing with
        texture-matrix state it did not update (Appendix A rule 1: the pair changes no state)."""
        self.respecified(out, raws, others, masks, with_unit_reselected, 'D18',
                         ('backend', 'layer', 'three-way'), ['--reselect-unit'])

    def d20(self, out, raws, others, masks):
        """D20 (README): where the raw host, with the current values queried right before every
        glPopAttrib (with_current_queried), draws another picture, and that picture is what the
        backend drew, the difference is Mesa's PopAttrib keeping a current value it should have
        restored (GL 1.3 6.1.15); a query changes no state (6.1)."""
        self.respecified(out, raws, others, masks, with_current_queried, 'D20',
                         ('backend', 'layer', 'three-way'))

    def d21(self, out, raws, others, masks):
        """D21 (README): where the raw host, given the lists' commands directly (lists_direct)
        and with every texture target of a unit disabled for each draw at which the native run
        of that text finds that unit's enabled cube map not cube complete
        (with_incomplete_untextured), draws another picture, and that picture is what the
        backend drew, Mesa sampled a cube map the spec makes incomplete (a bordered face)."""
        classes = ('backend', 'layer', 'three-way')
        cand = [i for i in range(len(out)) if out[i][0] in classes and out[i][1] == 'image'
                and i in masks and any('GL_TEXTURE_CUBE_MAP' in op for _, op, _ in raws[i].ops)]
        if not cand:
            return
        # the lists' commands given directly (GL 1.3 5.4), so that no noted draw is compiled
        src = [('text', lists_direct(raws[i]) or
                '\n'.join(op for _, op, _ in raws[i].ops) + '\n') for i in cand]
        noted = self.aux('native', src, ['--incomplete-notes', '--no-image'])
        texts = {id(raws[i]): with_incomplete_untextured(n, n.notes)
                 for i, n in zip(cand, noted) if n.complete}
        self.respecified(out, raws, others, masks, lambda s: texts.get(id(s)), 'D21', classes)

    def d22(self, out, raws, others, masks):
        """D22 (README): an image divergence of at most JITTER_MAX pixels where each differing
        pixel that the image rule does not excuse is drawn as the backend drew it by the raw host
        with every texture matrix, or the modelview matrix, rotated by 1e-5 radian about one of
        six axes (--tex-jitter; GL 1.3 2.1.1 asks floating-point results accurate to about 1 part in 10^5):
        a lookup or a sample that close to a texel or primitive edge may round either way
        (jitter_composite)."""
        cand = [i for i in range(len(out)) if out[i][0] in ('backend', 'layer', 'three-way')
                and out[i][1] == 'image' and i in masks and raws[i].image and others[i].image
                and 0 < len(off_seams(differing(raws[i].image, others[i].image), masks[i]))
                <= JITTER_MAX]
        if not cand:
            return
        src = [('text', '\n'.join(op for _, op, _ in raws[i].ops) + '\n') for i in cand]
        runs = []
        for a in range(0, len(JITTER_AXES), 2):
            got = self.both(('raw', src, ['--tex-jitter', JITTER_AXES[a]]),
                            ('raw', src, ['--tex-jitter', JITTER_AXES[a + 1]]))
            runs += list(got)
        for j, i in enumerate(cand):
            comp = jitter_composite(raws[i].image, others[i].image, [r[j].image for r in runs],
                                    masks[i])
            if comp is not None and image_verdict(comp, others[i].image, masks[i])[0] is True:
                out[i] = ('host-deviation:D22',) + out[i][1:]

    def d23(self, out, raws, others, masks):
        """D23 (README): where the raw host, given each GL_COMPILE_AND_EXECUTE list's commands
        directly and the list then compiled with GL_COMPILE, calls inlined (lists_direct; GL 1.3
        5.4: such commands "are executed as they are compiled"), draws another picture, and that
        picture is what the backend drew, the difference is Mesa's COMPILE_AND_EXECUTE."""
        self.respecified(out, raws, others, masks, lists_direct, 'D23',
                         ('backend', 'layer', 'three-way'))

    def d24(self, out, raws, others, masks):
        """D24 (README): where the raw host, given the lists' commands directly with each draw
        of a called list compiled alone into a list of its own and called at once, each Arrays
        op's compiled values pinned (lists_wrapped, pinned_seq; GL 1.3 5.4: the same program),
        and the vertices of incomplete last primitives left out (--whole-prims; 2.6.1: they
        are ignored), draws another picture, and that picture is what the backend drew, the
        difference is what Mesa's list execution carries from one command of a list to the
        next, or the ignored vertices it joins to the next draw's primitives (D15's kind, where
        the picture of a list's quads keeps the host's list triangulation)."""
        classes = ('backend', 'layer', 'three-way')
        cand = [i for i in range(len(out)) if out[i][0] in classes and out[i][1] == 'image'
                and i in masks and any(op.split()[0] in ('CallList', 'CallLists')
                                       for _, op, _ in raws[i].ops)]
        if not cand:
            return
        at = {i: compiled_arrays(raws[i]) for i in cand}
        need = [i for i in cand if at[i]]
        probes = self.aux('raw', [('text', pin_probe_text(raws[i], at[i])) for i in need],
                          ['--no-image'])
        seqs = {id(raws[i]): raws[i] for i in cand}
        for i, probe in zip(need, probes):
            seqs[id(raws[i])] = pinned_seq(raws[i], at[i], probe)
        self.respecified(out, raws, others, masks,
                         lambda s: lists_wrapped(seqs[id(s)]) if seqs.get(id(s)) else None,
                         'D24', classes, ['--whole-prims'])

    def respecified(self, out, raws, others, masks, variant, rule, classes, extra=()):
        """Re-runs the raw host on variant(raw) (a sequence the spec makes draw the same, or
        None; with the executor's options `extra`) for each image divergence of a class in
        `classes`; where that run draws what the backend drew and not what the raw host drew,
        the divergence is the host's: `rule`."""
        cand = [i for i in range(len(out)) if out[i][0] in classes and out[i][1] == 'image'
                and i in masks]
        texts = [(i, variant(raws[i])) for i in cand]
        texts = [(i, t) for i, t in texts if t is not None]
        if not texts:
            return
        src = [('text', t) for _, t in texts]
        # a sequence enabling seamless filtering is judged with the re-run's own seamless band
        seamless = [j for j, (i, _) in enumerate(texts) if enables_seamless(raws[i])]
        ff = self.pool.submit(self.aux, 'raw', [src[j] for j in seamless],
                              list(extra) + ['--no-seamless'])
        again, amask = self.both(('raw', src, list(extra)), ('raw', src, list(extra) + ['--mask']))
        flat = dict(zip(seamless, (x.image for x in ff.result())))
        for j, (i, _) in enumerate(texts):
            if again[j].image is None or amask[j].image is None:
                continue
            same_as_b = image_verdict(again[j].image, others[i].image,
                                      (amask[j].image, masks[i][1]), flat.get(j))[0] is True
            # both host runs filter seamlessly: no band between them
            same_as_raw = image_verdict(raws[i].image, again[j].image,
                                        (masks[i][0], amask[j].image))[0] is True
            if same_as_b and not same_as_raw:
                out[i] = ('host-deviation:' + rule,) + out[i][1:]

    def d25(self, out, raws, others, masks):
        """D25 (README): where the raw host, run again without the cube-map texgen modes of
        coordinates whose generation the sequence never enables (without_unused_cube_texgen_modes;
        such a mode generates nothing, GL 1.3 2.10.4), draws another picture, and that picture is
        what the backend drew, the difference is the host's: llvmpipe's drawing follows the
        mode of a coordinate whose generation is off, and an emulating backend keeps a cube
        mode from the host."""
        self.respecified(out, raws, others, masks, without_unused_cube_texgen_modes, 'D25',
                         ('backend', 'layer', 'three-way'))

    def d27(self, out, raws, others, masks):
        """D27 (README): D23 and D17 at once.  Where the raw host, given each
        GL_COMPILE_AND_EXECUTE list's commands directly (lists_direct; GL 1.3 5.4: they "are
        executed as they are compiled") and with a glFlush after every glEnd and glRect
        (--flush-ends; 5.5: Flush changes no pixel), draws another picture, and that picture is
        what the backend drew, the difference is llvmpipe's merge of a list's blocks into one
        draw, which a flush inside the list cannot undo (it is compiled, not executed) and D23's
        re-run keeps (it has no flush)."""
        self.respecified(out, raws, others, masks, lists_direct, 'D27',
                         ('backend', 'layer', 'three-way'), ['--flush-ends'])

    def d26(self, out, raws, others, masks):
        """D26 (README): GL 1.3 2.6.1, "If a specified polygon is nonconvex when projected onto
        the window, then the rendered polygon need only lie within the convex hull of the
        projected vertices defining its boundary" (quads and a quad strip's quads alike).  An
        image divergence that the image rule excuses once every pixel whose centre lies in the
        hull of such a quad or polygon (the raw host run again with --hulls, which notes them)
        is taken as drawn, and where the sequence without the ops that draw them agrees (judged
        as a whole), is a picture GL does not define."""
        cand = [i for i in range(len(out)) if out[i][0] in ('backend', 'layer', 'three-way')
                and out[i][1] == 'image' and i in masks and raws[i].image and others[i].image]
        if not cand:
            return
        src = [('text', '\n'.join(op for _, op, _ in raws[i].ops) + '\n') for i in cand]
        runs = self.aux('raw', src, ['--hulls', '--no-image'])
        inside = []
        for j, i in enumerate(cand):
            hulls = hull_polygons(runs[j])
            if not hulls:
                continue
            other = without_hulls(raws[i].image, others[i].image, hulls)
            mask = without_hulls(masks[i][0], masks[i][1], hulls)
            if image_verdict(raws[i].image, other, (masks[i][0], mask))[0] is True:
                drawn = {k for k, text in runs[j].notes if text.startswith('HULL ')}
                inside.append((i, '\n'.join(op for k, op, _ in raws[i].ops if k not in drawn) + '\n'))
        if not inside:
            return
        # ... and the rest of the program agrees: without the draws of those polygons, the
        # backend draws what the host draws (a difference of another primitive over the hull,
        # a line's, is no polygon's)
        rest = [('text', t) for _, t in inside]
        r, o = self.both(('raw', rest, []), (self.backend, rest, []))
        verdicts = self.judge_many(r, o, rest)
        for (i, _), (cls, _, _) in zip(inside, verdicts):
            if cls == 'ok' or cls.startswith('host-deviation'):
                out[i] = ('host-deviation:D26',) + out[i][1:]

    def d14(self, out, raws, others, masks):
        """D14 (README): GL 1.3 2.5, a command that generates an error "is ignored, so it has no
        effect on GL state or framebuffer contents".  Where the raw host run again without the
        single commands it refused draws another picture, and that picture is what the backend
        drew (the image rule, with that run's own mask), the backend's difference was the
        refused commands' effect on the host: clip answers a refused cube-map command itself,
        and it never reaches the host."""
        self.respecified(out, raws, others, masks, without_refused, 'D14', ('backend',))

    def d12(self, out, raws):
        """D12 (README): the raw host run again with a probe of its glBegin state after every
        op (d12_probe_text); a divergence the probe puts inside a glBegin that a list call left
        open is Mesa's, whatever native says (native passes the host's lists through)."""
        cand = [i for i in range(len(out)) if out[i][0] in ('backend', 'layer', 'three-way')
                and any(op.split()[0] in ('CallList', 'CallLists') for _, op, _ in raws[i].ops)]
        if not cand:
            return
        got = self.aux('raw', [('text', d12_probe_text(raws[i])) for i in cand], ['--no-image'])
        for j, i in enumerate(cand):
            if d12(d12_stuck(got[j]), out[i][1]):
                out[i] = ('host-deviation:D12',) + out[i][1:]

    def d13(self, out, raws, others, masks, sources):
        """D13 (README): where the raw host, given each cube face's GL_BGRA image as the same
        texels in GL_RGBA order, draws what the backend draws (the image rule, with that run's
        own mask), the divergence was Mesa sampling a BGRA face beside RGBA ones."""
        cand = [i for i in range(len(out)) if d13_candidate(out[i], raws[i])]
        if not cand:
            return
        src = [sources[i] for i in cand]
        again, amask = self.both(('raw', src, ['--bgra-as-rgba']),
                                 ('raw', src, ['--bgra-as-rgba', '--mask']))
        for j, i in enumerate(cand):
            if again[j].image is None or amask[j].image is None:
                continue
            ok, _ = image_verdict(again[j].image, others[i].image, (amask[j].image, masks[i][1]))
            if ok is True:
                out[i] = ('host-deviation:D13',) + out[i][1:]

    def judge(self, raw, other, source):
        return self.judge_many([raw], [other], [source])[0]


# ---------------------------------------------------------------------------------------------
# shrinking: delta debugging over op lines


def gen_text(runner, seed):
    p = subprocess.run([runner.a.exe, '--gen', '--seed', str(seed)] + runner.a.gen_args,
                       capture_output=True, text=True)
    return p.stdout


def op_lines(text):
    return [l for l in text.splitlines() if l and not l.startswith('#')]


def signature(judged):
    cls, where, _ = judged
    return cls


def ddmin(items, fails, log, admissible=None):
    """Smallest-found subsequence of items for which fails(candidates) reports failure.
    fails takes a list of candidate item lists and returns the index of the first failing one;
    admissible (if given) takes the same and returns whether each may be tried at all."""
    n = 2
    while len(items) >= 2:
        chunk = max(1, len(items) // n)
        parts = [items[i:i + chunk] for i in range(0, len(items), chunk)]
        cands = [(True, p) for p in parts] + \
                [(False, sum(parts[:i] + parts[i + 1:], [])) for i in range(len(parts))]
        cands = [(sub, c) for sub, c in cands if c and len(c) < len(items)]
        if admissible and cands:
            ok = admissible([c for _, c in cands])
            if not all(ok):
                log('  shrink: %d of %d candidates leave the profile, not tried' % (
                    len(ok) - sum(ok), len(ok)))
            cands = [sc for sc, keep in zip(cands, ok) if keep]
        hit = fails([c for _, c in cands]) if cands else None
        if hit is not None:
            subset, items = cands[hit]
            n = 2 if subset else max(n - 1, 2)
            log('  shrink: %d ops' % len(items))
            continue
        if n >= len(items):
            break
        n = min(len(items), n * 2)
    return items


class Profile:
    """--exact-filtering's profile while shrinking: a candidate may not sample a cube map
    outside it (wrap CLAMP_TO_EDGE, MIN = MAG in NEAREST/LINEAR) at a draw where the original
    sequence did not; otherwise it would shrink into a divergence of Mesa's cube sampling (it
    ignores cube wrap modes; its cube and 2D LOD differ) instead of the one it started from.
    The program decides by running the candidates (cubeshim-difftest --check-profile,
    dt_profile.c); a violation is (original line, what was sampled)."""

    def __init__(self, runner, lines, log=print):
        self.r, self.lines = runner, lines
        self.base = self.violations([list(range(len(lines)))])[0]
        if self.base is None:
            log('  shrink: the profile check did not complete; shrinking without it')
        elif self.base:
            log('  shrink: the sequence itself leaves the profile at %d draws; candidates may '
                'too, there only' % len(self.base))

    def violations(self, cands):
        texts = ['# seed: %d\n%s' % (i, '\n'.join(self.lines[j] for j in c))
                 for i, c in enumerate(cands)]
        got = self.r.replay('raw', texts, ['--check-profile'])[0]
        out = []
        for i, c in enumerate(cands):
            seq = got.get(i)
            ok = seq is not None and seq.complete and all(k < len(c) for k, _ in seq.notes)
            out.append({(c[k], note) for k, note in seq.notes} if ok else None)
        return out

    def admissible(self, cands):
        if self.base is None:
            return [True] * len(cands)
        return [v is not None and v <= self.base for v in self.violations(cands)]


def op_name(seq, where):
    """The first word of the op at which a divergence was found ('image', 'crash')."""
    if not isinstance(where, int):
        return where
    for k, op, _ in seq.ops:
        if k == where:
            return op.split()[0]
    return None


def shrink_key(seq, where, desc):
    """What a shrink keeps: the op name, or for the image the rule's verdict, so that a
    coverage divergence does not shrink into an unrelated pixel one ('image:coverage')."""
    if where == 'image':
        return 'image:' + ('coverage' if not desc.endswith('coverage differs at 0') else 'pixels')
    return op_name(seq, where)


def shrink(runner, judge, text, want, log=print):
    """want = (class, shrink_key): the divergence to keep while shrinking.  Under
    --exact-filtering every candidate tried stays inside the profile (Profile)."""
    backend = judge.backend
    lines = op_lines(text)

    def fails(cands):
        texts = ['# seed: %d\n%s' % (i, '\n'.join(lines[j] for j in c))
                 for i, c in enumerate(cands)]
        fr = judge.pool.submit(runner.replay, 'raw', texts)
        oth = runner.replay(backend, texts)[0]
        raw = fr.result()[0]
        idx = [i for i in range(len(cands)) if i in raw and i in oth]
        got = judge.judge_many([raw[i] for i in idx], [oth[i] for i in idx],
                               [('text', '\n'.join(lines[j] for j in cands[i])) for i in idx])
        for i, (cls, where, desc) in zip(idx, got):
            if (cls, shrink_key(raw[i], where, desc)) == want:
                return i
        return None

    profile = Profile(runner, lines, log) if runner.a.exact_filtering else None
    kept = ddmin(list(range(len(lines))), fails, log, profile.admissible if profile else None)
    return [lines[j] for j in kept]


# ---------------------------------------------------------------------------------------------
# commands


def side_b(a):
    return 'fault' if a.fault else a.backend


def signature(seq, where, desc):
    """What kind of divergence this is, for grouping: op name and the two error lists, or the
    image rule's verdict (coverage / pixels)."""
    if where == 'image':
        return 'image:' + ('coverage' if not desc.endswith('coverage differs at 0') else 'pixels')
    if not isinstance(where, int):
        return str(where)
    for k, op, _ in seq.ops:
        if k == where:
            errs = re.findall(r'raw "(e=[^ "]*)[^"]*", other "(e=[^ "]*)', desc)
            return op.split()[0] + (' %s/%s' % errs[0] if errs else ' result')
    return '?'


def judge_batch(judge, raw, oth, seeds, b, oerr):
    """[(seed, class, where, description, signature)] of one batch; stops at a missing seed."""
    out, have = [], []
    for s in seeds:
        if raw.get(s) is None or oth.get(s) is None:
            break
        have.append(s)
    got = judge.judge_many([raw[s] for s in have], [oth[s] for s in have],
                           [('seed', s) for s in have])
    for s, (cls, where, desc) in zip(have, got):
        out.append((s, cls, where, desc, signature(raw[s], where, desc) if cls != 'ok' else ''))
    if len(have) < len(seeds):
        # the batch process stopped (a timeout): this sequence is lost, the next batch goes on
        s = seeds[len(have)]
        tail = ' '.join(oerr.strip().splitlines()[-1:]) if oerr else ''
        cls = 'host-crash' if raw.get(s) is None else 'crash'
        out.append((s, cls, cls, 'no transcript through %s: %s' % (b, tail), cls))
    return out


def batch_next(raw, oth, first, n):
    """The seed the next batch starts at: after this batch, or after the sequence at which
    either side's process stopped (judge_batch counts it lost)."""
    for s in range(first, first + n):
        if raw.get(s) is None or oth.get(s) is None:
            return s + 1
    return first + n


def cmd_run(a):
    runner = Runner(a)
    b = side_b(a)
    judge = Judge(runner, b)
    t0 = time.time()
    if b != 'fault':
        runner.seeds(b, a.seed, 1)          # raises BackendMissing at once if b is not built
    counts, results = {}, []
    seed, end = a.seed, a.seed + a.count
    pool = ThreadPoolExecutor(max_workers=4)

    def launch(first):
        n = min(a.batch, end - first)
        return first, n, pool.submit(runner.seeds, 'raw', first, n), pool.submit(runner.seeds, b, first, n)

    pending = launch(seed) if seed < end else None
    while pending:
        first, n, fr, fo = pending
        (raw, _, _), (oth, _, oerr) = fr.result(), fo.result()
        nxt = batch_next(raw, oth, first, n)
        pending = launch(nxt) if nxt < end else None        # the next batch runs while we judge
        got = judge_batch(judge, raw, oth, list(range(first, first + n)), b, oerr)
        for r in got:
            counts[r[1]] = counts.get(r[1], 0) + 1
            if r[1] != 'ok':
                results.append(r)
        if not a.quiet:
            print('[%d/%d] %.0f s %s' % (nxt - a.seed, a.count, time.time() - t0,
                                         ' '.join('%s=%d' % kv for kv in sorted(counts.items()))),
                  file=sys.stderr, flush=True)
        fails = [r for r in results if not r[1].startswith('host-')]
        if a.stop_after and len(fails) >= a.stop_after:
            if pending:
                pending[2].cancel(), pending[3].cancel()
            break
    pool.shutdown(wait=True)
    return report(a, runner, judge, counts, results, time.time() - t0)


def save_reproducer(path, fields, lines):
    with open(path, 'w') as f:
        for k, v in fields:
            if v not in (None, ''):
                f.write('# %s: %s\n' % (k, v))
        f.write('\n'.join(lines) + '\n')


def write_results(path, counts, results, secs, generator):
    """OUT/results.tsv: the counts per class and every divergent sequence, one per line (what
    `difftest.py report` merges: a long run goes in chunks, scripts/difftest --chunk).  The
    first line names the generator: a seed is a sequence only with it."""
    with open(path + '.tmp', 'w') as f:
        f.write('# counts\t%s\t%.1f\tgenerator=%d\n' % (json.dumps(counts, sort_keys=True), secs,
                                                         generator))
        for s, cls, where, desc, sig in results:
            f.write('%d\t%s\t%s\t%s\t%s\n' % (s, cls, where, sig,
                                                desc.replace('\t', ' ').replace('\n', ' ')))
    os.replace(path + '.tmp', path)


def read_results(path):
    """(counts, results, secs, generator) of a results.tsv; None when it is missing or
    incomplete.  A file without `generator=N` is of generator 1 (written before there were two)."""
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError:
        return None
    if not lines or not lines[0].startswith('# counts\t'):
        return None
    head = lines[0].split('\t')
    counts, secs = head[1], head[2]
    generator = int(head[3].partition('=')[2]) if len(head) > 3 else 1
    results = []
    for l in lines[1:]:
        s, cls, where, sig, desc = l.split('\t', 4)
        results.append((int(s), cls, int(where) if where.isdigit() else where, desc, sig))
    return json.loads(counts), results, float(secs), generator


def print_groups(counts, results, secs, b, generator, seeds_max=40):
    total = sum(counts.values())
    print('%d sequences of generator %d in %.1f s (%.1f ms each, raw and %s side by side): %s' % (
        total, generator, secs, 1000 * secs / max(total, 1), b,
        ', '.join('%s %d' % kv for kv in sorted(counts.items()))))
    groups = {}
    for r in results:
        groups.setdefault((r[1], r[4]), []).append(r)
    print('%d kinds of divergence:' % len(groups))
    for (cls, sig), rs in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        s, _, where, desc, _ = rs[0]
        print('  %-16s %-48s %5d  e.g. seed %d at %s: %s' % (cls, sig, len(rs), s, where,
                                                           desc[:160]))
        if not cls.startswith('host-'):
            print('      seeds: ' + ' '.join(str(r[0]) for r in rs[:seeds_max or None]))
    return groups


def report(a, runner, judge, counts, results, secs):
    total = sum(counts.values())
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        write_results(os.path.join(a.out, 'results.tsv'), counts, results, secs, a.generator)
    groups = print_groups(counts, results, secs, side_b(a), a.generator)
    fails = [r for r in results if not r[1].startswith('host-')]
    shrunk, last_reproducer = 0, None
    for (cls, sig), rs in sorted(groups.items(), key=lambda kv: -len(kv[1])):
        if not a.shrink or cls.startswith('host-') or shrunk >= a.shrink_max:
            continue
        shrunk += 1
        s, _, where, desc, _ = rs[0]
        text = gen_text(runner, s)
        raw1 = runner.seeds('raw', s, 1)[0].get(s, Seq(0))
        lines = shrink(runner, judge, text, (cls, shrink_key(raw1, where, desc)),
                       log=lambda m: print(m, file=sys.stderr))
        print('minimal reproducer, seed %d [%s %s], %d of %d ops:' % (
            s, cls, sig, len(lines), len(op_lines(text))))
        for l in lines:
            print('    ' + l)
        last_reproducer = lines
        if a.out:
            os.makedirs(a.out, exist_ok=True)
            save_reproducer(os.path.join(a.out, 'seed-%d.seq' % s), [
                ('seed', s), ('generator', a.generator), ('backend', side_b(a)), ('fault', a.fault), ('class', cls),
                ('signature', sig), ('sequences with it', '%d of %d' % (len(rs), total)),
                ('first divergence', desc[:300])], lines)
    if a.expect_failures:
        return judge_control(a, fails, last_reproducer)
    fails, bad = judge_known(a, fails)
    print('PASS' if not fails and not bad else 'FAIL: %d diverging sequences' % len(fails))
    return 1 if fails or bad else 0


def read_known(path):
    """--known FILE: the open divergences, one per line, `SEED CLASS SIGNATURE... # why`.
    CLASS and SIGNATURE are fnmatch patterns; a CLASS written `~PATTERN` is a divergence that
    does not show on every run (the host's image depends on heap addresses, README), so its
    absence does not fail the run."""
    known = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            body, _, why = line.partition('#')
            words = body.split()
            if not words:
                continue
            if len(words) < 3 or not words[0].isdigit() or not why.strip():
                sys.exit('cubeshim: error: %s:%d: expected "SEED CLASS SIGNATURE # why"' % (path, n))
            known[int(words[0])] = (words[1], ' '.join(words[2:]), why.strip())
    return known


def judge_known(a, fails):
    """Divergences listed in --known are open bugs: reported as such, not failed; each must
    still diverge in the listed way (a fixed one fails the run until it leaves the list), and
    any divergence not listed fails."""
    if not a.known:
        return fails, 0
    known = {k: v for k, v in read_known(a.known).items() if a.seed <= k < a.seed + a.count}
    new, seen = [], set()
    for r in fails:
        k = known.get(r[0])
        if k and fnmatch.fnmatchcase(r[1], k[0].lstrip('~')) and fnmatch.fnmatchcase(r[4], k[1]):
            seen.add(r[0])
            print('KNOWN OPEN: seed %d %s %s: %s' % (r[0], r[1], r[4], k[2]))
        else:
            new.append(r)
    gone = sorted(k for k in set(known) - seen if not known[k][0].startswith('~'))
    for k in gone:
        print('FAIL: seed %d no longer diverges as %s %s: take it off %s' % (
            k, known[k][0], known[k][1], a.known))
    print('%d known open divergences (%s), %d new' % (len(seen), a.known, len(new)))
    return new, len(gone)


def judge_control(a, fails, reproducer):
    """A negative control passes when the run found the injected fault as a backend divergence
    and (with --shrink) shrank it to a few ops that include the faulty call."""
    problems = []
    if not fails:
        problems.append('no divergence found')
    elif any(r[1] != 'backend' for r in fails):
        problems.append('classified %s, not backend' % sorted(set(r[1] for r in fails)))
    if a.shrink and a.reproducer_max:
        if reproducer is None:
            problems.append('nothing was shrunk')
        elif len(reproducer) > a.reproducer_max:
            problems.append('the reproducer has %d ops, more than %d' % (len(reproducer),
                                                                        a.reproducer_max))
        elif a.reproducer_has and not any(a.reproducer_has in l for l in reproducer):
            problems.append('the reproducer lacks "%s"' % a.reproducer_has)
    for p in problems:
        print('FAIL: negative control (fault %s): %s' % (a.fault, p))
    if not problems:
        print('PASS: the negative control (fault %s) found %d diverging sequences%s' % (
            a.fault, len(fails), ', shrunk to %d ops' % len(reproducer) if reproducer else ''))
    return 1 if problems else 0


def read_seq(path):
    with open(path) as f:
        text = f.read()
    meta = dict(re.findall(r'^# (\w[\w ]*): (.*)$', text, re.M))
    return text, meta


def cmd_replay(a):
    """Replays regression files; each says its backend (and fault), and what to expect
    (`# expect: backend` for the controls; the default is that no divergence remains)."""
    runner = Runner(a)
    failed = skipped = 0
    for path in a.files:
        text, meta = read_seq(path)
        b = side_b(a) if a.force_backend else meta.get('backend', side_b(a))
        if b == 'fault':
            a.fault = meta.get('fault', a.fault)
        judge = Judge(runner, b)
        expect = meta.get('expect', 'ok')
        # A file may hold several sequences separated by '---' lines: each is judged on its own
        # (one run each, so their '# seed:' lines cannot collide), and every one must pass.
        parts = [t for t in re.split(r'^---[ \t]*$', text, flags=re.M) if op_lines(t)]
        try:
            verdicts = []
            for k, part in enumerate(parts):
                raw = next(iter(runner.replay('raw', [part])[0].values()), Seq(0))
                if not raw.complete and expect != 'host-crash':
                    # llvmpipe crashes now and then in a sequence it otherwise completes (its
                    # image and crashes depend on heap addresses: README, Mesa findings); a
                    # comparison needs a raw run, so the raw host gets one more, said so.
                    print('note %s: the raw host did not complete the sequence; run again' %
                          os.path.basename(path))
                    raw = next(iter(runner.replay('raw', [part])[0].values()), Seq(0))
                oth = next(iter(runner.replay(b, [part])[0].values()), Seq(0))
                verdicts.append((k,) + judge.judge(raw, oth, ('text', part)))
        except BackendMissing as e:
            print('skip %s: %s' % (os.path.basename(path), e))
            skipped += 1
            continue
        for k, cls, where, desc in verdicts:
            good = cls == expect or (expect == 'ok' and cls.startswith('host-deviation'))
            print('%s %s%s [%s]: %s%s (expect %s)%s' % (
                'ok  ' if good else 'FAIL', os.path.basename(path),
                ' part %d' % (k + 1) if len(parts) > 1 else '', b, cls,
                '' if where is None else ' at %s' % where, expect, '' if good else ': ' + desc[:300]))
            failed += not good
    if failed:
        return 1
    return SKIP if skipped == len(a.files) else 0


def cmd_shrink(a):
    runner = Runner(a)
    judge = Judge(runner, side_b(a))
    text = gen_text(runner, a.seed)
    raw = runner.seeds('raw', a.seed, 1)[0].get(a.seed, Seq(0))
    oth = runner.seeds(side_b(a), a.seed, 1)[0].get(a.seed, Seq(0))
    cls, where, desc = judge.judge(raw, oth, ('seed', a.seed))
    print('seed %d: %s at %s: %s' % (a.seed, cls, where, desc))
    if cls == 'ok' or cls.startswith('host-deviation'):
        return 0
    lines = shrink(runner, judge, text, (cls, shrink_key(raw, where, desc)),
                   log=lambda m: print(m, file=sys.stderr))
    out = '# name: %s\n# why: %s\n# seed: %d\n# generator: %d\n# backend: %s\n%s# class: %s\n# first divergence: %s\n%s\n' % (
        a.save or 'seed-%d' % a.seed, a.why or '', a.seed, a.generator, side_b(a),
        '# fault: %s\n' % a.fault if a.fault else '', cls, desc[:300], '\n'.join(lines))
    print(out)
    if a.save:
        path = os.path.join(HERE, 'regress', a.save + '.seq')
        with open(path, 'w') as f:
            f.write(out)
        print('wrote ' + path)
    return 1


def cmd_report(a):
    """The merged report of the runs whose --out directories (or results.tsv files) are given."""
    counts, results, secs, missing, generators = {}, [], 0.0, [], set()
    for path in a.files:
        got = read_results(os.path.join(path, 'results.tsv') if os.path.isdir(path) else path)
        if got is None:
            missing.append(path)
            continue
        generators.add(got[3])
        for k, v in got[0].items():
            counts[k] = counts.get(k, 0) + v
        results += got[1]
        secs += got[2]
    if not a.files or len(missing) == len(a.files):
        print('cubeshim: error: difftest.py report: no results.tsv in %s' % (' '.join(a.files) or
                                                                             'no directory given'))
        return 2
    if len(generators) > 1:
        # one seed, two sequences: a merged list of seeds would name neither
        print('cubeshim: error: difftest.py report: the runs are of generators %s; report each '
              'generator\'s runs on their own' % ', '.join(map(str, sorted(generators))))
        return 2
    results.sort(key=lambda r: r[0])
    print_groups(counts, results, secs, a.backend, generators.pop(), a.seeds_max)
    for m in missing:
        print('incomplete: no finished run in %s' % m)
    fails = [r for r in results if not r[1].startswith('host-')]
    print('PASS' if not fails and not missing else 'FAIL: %d diverging sequences%s' % (
        len(fails), ', %d runs missing' % len(missing) if missing else ''))
    return 1 if fails or missing else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('command', choices=('run', 'replay', 'shrink', 'report'))
    ap.add_argument('files', nargs='*')
    ap.add_argument('--exe')
    ap.add_argument('--launcher')
    ap.add_argument('--backend', default='clip')
    ap.add_argument('--force-backend', action='store_true', help='replay: ignore the files\' backend')
    ap.add_argument('--fault', help='the other side is the raw host with tests/difftest/fault.c '
                                    'preloaded, injecting this fault (negative control)')
    ap.add_argument('--preload', help='the fault library')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--count', type=int, default=200)
    ap.add_argument('--batch', type=int, default=100)
    ap.add_argument('--driver', default='llvmpipe')
    ap.add_argument('--timeout', type=int, default=600, help='per batch process (at least 30 s a sequence)')
    ap.add_argument('--seq-timeout', type=int, default=30, help='one sequence (its own alarm)')
    ap.add_argument('--exact-filtering', action='store_true',
                    help='generate cube sampling the spec fixes and Mesa honours (dt_gen.c)')
    ap.add_argument('--generator', type=int, choices=(1, 2), default=2,
                    help='which generator makes a seed\'s sequence (dt.h): 1, the 10^5 run\'s '
                         'until 2026-12-15; 2, planar convex quads and polygons (default)')
    ap.add_argument('--known', help='run: a file of open divergences (read_known)')
    ap.add_argument('--shrink', action='store_true')
    ap.add_argument('--shrink-max', type=int, default=5)
    ap.add_argument('--out')
    ap.add_argument('--save')
    ap.add_argument('--why')
    ap.add_argument('--show', type=int, default=20)
    ap.add_argument('--quiet', action='store_true')
    ap.add_argument('--expect-failures', action='store_true')
    ap.add_argument('--stop-after', type=int, default=0, help='stop after this many failures')
    ap.add_argument('--reproducer-max', type=int, default=0)
    ap.add_argument('--reproducer-has')
    ap.add_argument('--seeds-max', type=int, default=40,
                    help='report: seeds listed per kind (0: all)')
    a = ap.parse_intermixed_args()
    a.gen_args = (['--exact-filtering'] if a.exact_filtering else []) + ['--generator',
                                                                         str(a.generator)]
    if a.command != 'report' and not (a.exe and a.launcher):
        ap.error('%s needs --exe and --launcher' % a.command)
    try:
        return {'run': cmd_run, 'replay': cmd_replay, 'shrink': cmd_shrink,
                'report': cmd_report}[a.command](a)
    except BackendMissing as e:
        print('SKIP: ' + str(e))
        return SKIP


if __name__ == '__main__':
    sys.exit(main())
